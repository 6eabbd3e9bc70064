#include "gg/config/explore_printer.h"

#include <filesystem>
#include <vector>

#include "yaml_reader.h"
#include <yaml-cpp/yaml.h>

#include "gg/planners/local_stage.h"

namespace gg::config {
namespace {

// A YAML mapping filled key by key in the order the loader documents them.
class Section {
 public:
  Section& real(const char* key, double v) { return text(key, shortest(v)); }
  Section& whole(const char* key, long long v) { return text(key, std::to_string(v)); }
  Section& flag(const char* key, bool v) { return text(key, v ? "true" : "false"); }
  Section& text(const char* key, const std::string& v) {
    node_[key] = v;
    return *this;
  }
  Section& list(const char* key, const std::vector<std::string>& items) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const std::string& i : items) seq.push_back(i);
    seq.SetStyle(YAML::EmitterStyle::Flow);
    node_[key] = seq;
    return *this;
  }
  Section& section(const char* key, const Section& s) {
    node_[key] = s.node_;
    return *this;
  }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_{YAML::NodeType::Map};
};

Section robot(const map::RobotConfig& r) {
  using map::RobotConfig;
  Section s;
  s.text("shape", r.shape == RobotConfig::Shape::kBox ? "box" : "cylinder")
      .real("radius", r.radius)
      .real("length", r.length)
      .real("width", r.width)
      .real("body_height", r.body_height)
      .real("ground_clearance", r.ground_clearance)
      .real("sensor_height", r.sensor_height)
      .real("max_step", r.max_step)
      .real("max_slope_deg", r.max_slope_deg)
      .real("min_floor_support", r.min_floor_support)
      .real("observed_half_height", r.observed_half_height)
      .text("unobserved_floor", r.unobserved_floor == RobotConfig::UnobservedFloor::kAssumeLevel
                                    ? "assume_level"
                                    : "frontier");
  return s;
}

Section sensor(const sensor::LidarConfig& l) {
  Section s;
  s.whole("num_beams", l.num_beams)
      .real("vertical_min_deg", l.vertical_min_deg)
      .real("vertical_max_deg", l.vertical_max_deg)
      .whole("horizontal_samples", l.horizontal_samples)
      .real("max_range", l.max_range)
      .real("min_range", l.min_range)
      .real("rate_hz", l.rate_hz)
      .whole("threads", l.threads);
  return s;
}

Section mapSection(const map::MapConfig& c) {
  Section s;
  s.real("resolution", c.resolution)
      .real("prob_hit", c.prob_hit)
      .real("prob_miss", c.prob_miss)
      .real("clamp_min", c.clamp_min)
      .real("clamp_max", c.clamp_max)
      .real("occupancy_threshold", c.occupancy_threshold)
      .real("max_range", c.max_range)
      .flag("keep_occupied", c.keep_occupied)
      .real("terrain_resolution", c.terrain_resolution)
      .real("drop_clearance", c.drop_clearance)
      .flag("exact_footprint", c.exact_footprint)
      .flag("step_shadows", c.step_shadows);
  return s;
}

Section loop(const explore::LoopConfig& l) {
  Section s;
  s.real("max_speed_mps", l.max_speed_mps)
      .real("max_yaw_rate_dps", l.max_yaw_rate_dps)
      .real("control_dt_s", l.control_dt_s)
      .real("turn_in_place_deg", l.turn_in_place_deg)
      .real("waypoint_tolerance_m", l.waypoint_tolerance_m)
      .real("replan_period_s", l.replan_period_s)
      .real("lookahead_m", l.lookahead_m)
      .real("planning_margin_m", l.planning_margin_m)
      .real("backoff_m", l.backoff_m)
      .whole("no_gain_windows", l.no_gain_windows)
      .real("clean_radius_m", l.clean_radius_m)
      .real("progress_timeout_s", l.progress_timeout_s)
      .flag("end_without_frontiers", l.end_without_frontiers)
      .flag("frontier_approach", l.frontier_approach)
      .flag("reach_plan", l.reach_plan)
      .flag("floor_frontiers", l.floor_frontiers)
      .flag("floor_frontiers_whole_map", l.floor_frontiers_whole_map)
      .whole("reach_attempts", l.reach_attempts)
      .real("reach_radius_m", l.reach_radius_m)
      .real("candidate_refresh_m", l.candidate_refresh_m)
      .real("frontier_lattice_m", l.frontier_lattice_m)
      .real("frontier_reach_m", l.frontier_reach_m)
      .real("link_radius_m", l.link_radius_m)
      .real("merge_distance_m", l.merge_distance_m)
      .real("coverage_period_s", l.coverage_period_s)
      .flag("startup_turn", l.startup_turn)
      .whole("max_iterations", l.max_iterations)
      .real("max_sim_time_s", l.max_sim_time_s)
      .real("stall_time_s", l.stall_time_s)
      .real("stall_min_gain", l.stall_min_gain)
      .real("gainless_distance_m", l.gainless_distance_m)
      .real("gainless_min_gain", l.gainless_min_gain)
      .flag("return_home", l.return_home)
      .real("planner_time_limit_s", l.planner_time_limit_s)
      .flag("global_vch_memory", l.global_vch_memory);
  return s;
}

Section gainSection(const gain::GainConfig& g) {
  const gain::RankingConfig& k = g.ranking;
  Section ranking;
  ranking.real("min_gain_range_m", k.min_gain_range_m)
      .real("direction_coeff", k.direction_coeff)
      .real("degressive_coeff", k.degressive_coeff)
      .real("surround_range_m", k.surround_range_m)
      .real("density_coeff", k.density_coeff)
      .real("dtw_log_floor", k.dtw_log_floor);
  const Vec3& w = g.window_half_extent_m;
  Section s;
  s.text("method", toString(g.method))
      .real("range_m", g.range_m)
      .real("slab_below_m", g.slab_below_m)
      .real("slab_above_m", g.slab_above_m)
      .real("cell_size_m", g.cell_size_m)
      .text("crossing_rule", toString(g.crossing_rule))
      .text("edge_passability", toString(g.edge_passability))
      .real("known_cell_weight", g.known_cell_weight)
      .flag("beyond_window_passable", g.beyond_window_passable)
      .real("hull_wall_radius_m", g.hull_wall_radius_m)
      .real("min_effective_gain", g.min_effective_gain)
      .real("vertical_fov_deg", g.vertical_fov_deg)
      .flag("reproduce_dsvp_fov_bug", g.reproduce_dsvp_fov_bug)
      .flag("clip_to_window", g.clip_to_window)
      .list("window_half_extent_m", {shortest(w.x()), shortest(w.y()), shortest(w.z())})
      .section("ranking", ranking);
  return s;
}

Section hullSection(const hull::HullConfig& h) {
  std::vector<std::string> labels;
  for (const PointLabel l : h.label_precedence) labels.push_back(toString(l));
  Section s;
  s.real("downsample_cell", h.downsample_cell)
      .real("max_edge_length", h.max_edge_length)
      .real("narrow_gap_length", h.narrow_gap_length)
      .real("storey_band_m", h.storey_band_m)
      .text("narrow_gap_measure", toString(h.narrow_gap_measure))
      .list("label_precedence", labels);
  return s;
}

}  // namespace

std::string exploreFileYaml(const ExploreFile& file) {
  const explore::ExploreConfig& c = file.config;
  Section top;
  top.text("world", std::filesystem::absolute(file.world).lexically_normal().string());
  if (file.overrides.start) {
    Section start;
    start.real("x", file.overrides.start->x)
        .real("y", file.overrides.start->y)
        .real("yaw", file.overrides.start->yaw);
    if (file.overrides.start_probe_z) start.real("probe_z", *file.overrides.start_probe_z);
    top.section("start", start);
  }
  top.whole("seed", c.seed)
      .flag("shadow_gain", c.shadow_gain)
      .section("robot", robot(c.robot))
      .section("sensor", sensor(c.sensor))
      .section("map", mapSection(c.map))
      .section("loop", loop(c.loop));
  Section planner;
  for (const auto& [key, value] : planners::effectivePlannerParams(c.planner_params)) {
    planner.text(key.c_str(), value);
  }
  top.section("planner", planner)
      .section("gain", gainSection(c.gain))
      .section("hull", hullSection(c.hull));
  YAML::Emitter out;
  out << top.node();
  return std::string(out.c_str()) + "\n";
}

}  // namespace gg::config
