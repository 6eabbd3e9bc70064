#include "gg/config/explore_loader.h"

#include <filesystem>

#include "planner_sections.h"
#include "yaml_reader.h"

#include "gg/common/error.h"

namespace gg::config {
namespace {

int integer(YamlMap& m, const std::string& key, int fallback) {
  return static_cast<int>(m.whole(key, fallback, -1000000000, 1000000000));
}

void readRobot(YamlMap& m, map::RobotConfig& r) {
  const std::string shape =
      m.string("shape", r.shape == map::RobotConfig::Shape::kBox ? "box" : "cylinder");
  if (shape != "cylinder" && shape != "box") m.fail("shape", "must be cylinder or box");
  r.shape = shape == "box" ? map::RobotConfig::Shape::kBox : map::RobotConfig::Shape::kCylinder;
  r.radius = m.number("radius", r.radius);
  r.length = m.number("length", r.length);
  r.width = m.number("width", r.width);
  r.body_height = m.number("body_height", r.body_height);
  r.ground_clearance = m.number("ground_clearance", r.ground_clearance);
  r.sensor_height = m.number("sensor_height", r.sensor_height);
  r.max_step = m.number("max_step", r.max_step);
  r.max_slope_deg = m.number("max_slope_deg", r.max_slope_deg);
  r.min_floor_support = m.number("min_floor_support", r.min_floor_support);
  r.observed_half_height = m.number("observed_half_height", r.observed_half_height);
  const bool level = r.unobserved_floor == map::RobotConfig::UnobservedFloor::kAssumeLevel;
  const std::string floor = m.string("unobserved_floor", level ? "assume_level" : "frontier");
  if (floor != "frontier" && floor != "assume_level") {
    m.fail("unobserved_floor", "must be frontier or assume_level");
  }
  r.unobserved_floor = floor == "assume_level" ? map::RobotConfig::UnobservedFloor::kAssumeLevel
                                               : map::RobotConfig::UnobservedFloor::kFrontier;
}

void readSensor(YamlMap& m, sensor::LidarConfig& l) {
  l.num_beams = integer(m, "num_beams", l.num_beams);
  l.vertical_min_deg = m.number("vertical_min_deg", l.vertical_min_deg);
  l.vertical_max_deg = m.number("vertical_max_deg", l.vertical_max_deg);
  l.horizontal_samples = integer(m, "horizontal_samples", l.horizontal_samples);
  l.max_range = m.number("max_range", l.max_range);
  l.min_range = m.number("min_range", l.min_range);
  l.rate_hz = m.number("rate_hz", l.rate_hz);
  l.threads = integer(m, "threads", l.threads);
}

void readMap(YamlMap& m, map::MapConfig& c) {
  c.resolution = m.number("resolution", c.resolution);
  c.prob_hit = m.number("prob_hit", c.prob_hit);
  c.prob_miss = m.number("prob_miss", c.prob_miss);
  c.clamp_min = m.number("clamp_min", c.clamp_min);
  c.clamp_max = m.number("clamp_max", c.clamp_max);
  c.occupancy_threshold = m.number("occupancy_threshold", c.occupancy_threshold);
  c.max_range = m.number("max_range", c.max_range);
  c.keep_occupied = m.boolean("keep_occupied", c.keep_occupied);
  c.terrain_resolution = m.number("terrain_resolution", c.terrain_resolution);
  c.drop_clearance = m.number("drop_clearance", c.drop_clearance);
  c.exact_footprint = m.boolean("exact_footprint", c.exact_footprint);
  c.step_shadows = m.boolean("step_shadows", c.step_shadows);
}

void readLoop(YamlMap& m, explore::LoopConfig& l) {
  l.max_speed_mps = m.number("max_speed_mps", l.max_speed_mps);
  l.max_yaw_rate_dps = m.number("max_yaw_rate_dps", l.max_yaw_rate_dps);
  l.control_dt_s = m.number("control_dt_s", l.control_dt_s);
  l.turn_in_place_deg = m.number("turn_in_place_deg", l.turn_in_place_deg);
  l.waypoint_tolerance_m = m.number("waypoint_tolerance_m", l.waypoint_tolerance_m);
  l.replan_period_s = m.number("replan_period_s", l.replan_period_s);
  l.lookahead_m = m.number("lookahead_m", l.lookahead_m);
  l.planning_margin_m = m.number("planning_margin_m", l.planning_margin_m);
  l.backoff_m = m.number("backoff_m", l.backoff_m);
  l.no_gain_windows = integer(m, "no_gain_windows", l.no_gain_windows);
  l.clean_radius_m = m.number("clean_radius_m", l.clean_radius_m);
  l.progress_timeout_s = m.number("progress_timeout_s", l.progress_timeout_s);
  l.end_without_frontiers = m.boolean("end_without_frontiers", l.end_without_frontiers);
  l.frontier_approach = m.boolean("frontier_approach", l.frontier_approach);
  l.reach_plan = m.boolean("reach_plan", l.reach_plan);
  l.floor_frontiers = m.boolean("floor_frontiers", l.floor_frontiers);
  l.floor_frontiers_whole_map = m.boolean("floor_frontiers_whole_map", l.floor_frontiers_whole_map);
  l.reach_attempts = integer(m, "reach_attempts", l.reach_attempts);
  l.reach_radius_m = m.number("reach_radius_m", l.reach_radius_m);
  l.candidate_refresh_m = m.number("candidate_refresh_m", l.candidate_refresh_m);
  l.frontier_lattice_m = m.number("frontier_lattice_m", l.frontier_lattice_m);
  l.frontier_reach_m = m.number("frontier_reach_m", l.frontier_reach_m);
  l.link_radius_m = m.number("link_radius_m", l.link_radius_m);
  l.merge_distance_m = m.number("merge_distance_m", l.merge_distance_m);
  l.coverage_period_s = m.number("coverage_period_s", l.coverage_period_s);
  l.startup_turn = m.boolean("startup_turn", l.startup_turn);
  l.max_iterations = integer(m, "max_iterations", l.max_iterations);
  l.max_sim_time_s = m.number("max_sim_time_s", l.max_sim_time_s);
  l.stall_time_s = m.number("stall_time_s", l.stall_time_s);
  l.gainless_distance_m = m.number("gainless_distance_m", l.gainless_distance_m);
  l.gainless_min_gain = m.number("gainless_min_gain", l.gainless_min_gain);
  l.stall_min_gain = m.number("stall_min_gain", l.stall_min_gain);
  l.return_home = m.boolean("return_home", l.return_home);
  l.planner_time_limit_s = m.number("planner_time_limit_s", l.planner_time_limit_s);
  l.global_vch_memory = m.boolean("global_vch_memory", l.global_vch_memory);
}

// Reads an optional section with `read` and rejects its unknown keys.
template <typename T, typename F>
void section(YamlMap& top, const char* key, T& target, F read) {
  if (!top.has(key)) return;
  YamlMap m = top.map(key);
  read(m, target);
  m.finish();
}

}  // namespace

std::pair<std::string, std::string> parseSetting(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("setting '" + text + "': expected KEY=VALUE, e.g. planner.max_extension=1.5");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

ExploreFile loadExploreFile(const std::string& path, const Settings& settings) {
  YAML::Node root = loadYamlFile(path);
  for (const auto& [key, value] : settings) applySetting(root, key, value, path);
  YamlMap top(root, path, "");
  ExploreFile out;
  explore::ExploreConfig& c = out.config;
  try {
    if (!top.has("world")) top.fail("world", "is required (the world file, relative to this one)");
    const std::filesystem::path world(top.string("world", ""));
    out.world = (world.is_absolute() ? world : std::filesystem::path(path).parent_path() / world)
                    .lexically_normal()
                    .string();
    if (top.has("start")) {
      YamlMap s = top.map("start");
      Pose2 p;
      p.x = s.number("x");
      p.y = s.number("y");
      p.yaw = s.number("yaw", 0.0);
      if (s.has("probe_z")) out.overrides.start_probe_z = s.number("probe_z");
      s.finish();
      out.overrides.start = p;
    }
    const int seed = integer(top, "seed", static_cast<int>(c.seed));
    if (seed < 0) top.fail("seed", "must be >= 0");
    c.seed = static_cast<unsigned>(seed);
    c.shadow_gain = top.boolean("shadow_gain", c.shadow_gain);
    section(top, "robot", c.robot, readRobot);
    section(top, "sensor", c.sensor, readSensor);
    section(top, "map", c.map, readMap);
    section(top, "loop", c.loop, readLoop);
    // The planner sections start from the exploration defaults (explorationGain()), not from
    // a planning file's library defaults.
    PlannerFile planner;
    planner.planner_params = c.planner_params;
    planner.gain = c.gain;
    planner.hull = c.hull;
    readPlannerSections(top, path, planner);
    c.planner_params = planner.planner_params;
    c.gain = planner.gain;
    c.hull = planner.hull;
    top.finish();
    c.validate();
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw ConfigError(path + ": " + what);
  }
  return out;
}

}  // namespace gg::config
