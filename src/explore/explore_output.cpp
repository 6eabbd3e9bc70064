#include "gg/explore/explore_output.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/hull/hull_input.h"

namespace gg::explore {

namespace fs = std::filesystem;

namespace {

// The shortest decimal that reads back as v (deterministic, locale-free); JSON null for NaN.
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

std::string fixed(double v, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

std::string optionalNum(const std::optional<double>& v) { return v ? num(*v) : "null"; }

// Mean, 95th percentile (nearest rank) and maximum of one phase over the iterations.
std::string phaseStats(const explore::ExploreResult& r, double explore::PhaseTimes::*field) {
  std::vector<double> v;
  for (const explore::IterationRecord& it : r.iterations) v.push_back(it.wall.*field);
  double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
  if (!v.empty()) {
    for (double x : v) mean += x;
    mean /= v.size();
    std::sort(v.begin(), v.end());
    const std::size_t mid = v.size() / 2;
    median = v.size() % 2 == 1 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
    p95 = v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * v.size())) - 1)];
    max = v.back();
  }
  return "{\"mean\": " + fixed(mean, 3) + ", \"median\": " + fixed(median, 3) +
         ", \"p95\": " + fixed(p95, 3) + ", \"max\": " + fixed(max, 3) + "}";
}

}  // namespace

std::string readFileBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string metricsJson(const explore::ExploreResult& r, const RunInfo& info,
                        const explore::ExploreConfig& config) {
  using explore::PhaseTimes;
  char hash[24];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(info.config_hash));
  std::size_t collisions = r.collisions.size();
  std::ostringstream o;
  o << "{\n";
  o << "  \"method\": " << quoted(info.method) << ",\n";
  o << "  \"world\": " << quoted(info.world) << ",\n";
  o << "  \"config\": " << quoted(info.config_file) << ",\n";
  o << "  \"config_hash\": \"" << hash << "\",\n";
  o << "  \"seed\": " << info.seed << ",\n";
  o << "  \"shadow_gain\": " << (info.shadow_gain ? "true" : "false") << ",\n";
  o << "  \"completed\": " << (r.completed ? "true" : "false") << ",\n";
  o << "  \"termination_reason\": " << quoted(explore::toString(r.termination)) << ",\n";
  o << "  \"returned_home\": " << (r.returned_home ? "true" : "false") << ",\n";
  o << "  \"sim_time_s\": " << num(r.sim_time_s) << ",\n";
  o << "  \"time_to_95_s\": " << optionalNum(r.time_to_95_s) << ",\n";
  o << "  \"time_to_99_s\": " << optionalNum(r.time_to_99_s) << ",\n";
  o << "  \"distance_m\": " << num(r.distance_m) << ",\n";
  o << "  \"observed_coverage\": " << num(r.coverage.observedFraction()) << ",\n";
  o << "  \"floor_coverage\": " << num(r.coverage.floorFraction()) << ",\n";
  o << "  \"graph_reach\": " << num(r.graph_reach) << ",\n";
  o << "  \"graph_reach_time_to_95_s\": " << optionalNum(r.reach_time_to_95_s) << ",\n";
  o << "  \"graph_reach_time_to_99_s\": " << optionalNum(r.reach_time_to_99_s) << ",\n";
  o << "  \"storeys\": [";
  for (std::size_t k = 0; k < r.storeys.size(); ++k) {
    const explore::StoreyResult& st = r.storeys[k];
    o << (k ? ", " : "") << "{\"storey\": " << k << ", \"mean_ground_z\": " << num(st.mean_ground_z)
      << ", \"reachable_area_m2\": " << num(st.reachable_m2)
      << ", \"observed_coverage\": " << num(st.observed_coverage)
      << ", \"graph_reach\": " << num(st.graph_reach)
      << ", \"visited\": " << (st.visited ? "true" : "false") << "}";
  }
  o << "],\n";
  o << "  \"reachable_area_m2\": " << num(r.coverage.reachable_m2) << ",\n";
  o << "  \"observed_area_m2\": " << num(r.coverage.observed_m2) << ",\n";
  o << "  \"explored_volume_m3\": " << num(r.coverage.explored_volume_m3) << ",\n";
  o << "  \"collisions\": " << collisions << ",\n";
  o << "  \"scan_hole_refusals\": " << r.scan_hole_refusals.size() << ",\n";
  o << "  \"iterations\": " << r.iterations.size() << ",\n";
  o << "  \"local_iterations\": " << r.local_iterations << ",\n";
  o << "  \"global_relocations\": " << r.global_relocations << ",\n";
  o << "  \"planner_time_limits\": " << r.planner_time_limits << ",\n";
  o << "  \"obstacle_stops\": " << r.obstacle_stops << ",\n";
  o << "  \"watchdog_relocations\": " << r.watchdog_relocations << ",\n";
  o << "  \"gainless_relocations\": " << r.gainless_relocations << ",\n";
  o << "  \"reach_plans\": " << r.reach_plans << ",\n";
  o << "  \"reach_plans_found\": " << r.reach_plans_found << ",\n";
  o << "  \"max_speed_mps\": " << num(config.loop.max_speed_mps) << ",\n";
  o << "  \"replan_period_s\": " << num(config.loop.replan_period_s) << ",\n";
  // The first 100 refused steps of a list (collisions, scan-hole refusals) as a JSON array.
  const auto events = [&](const char* key, const std::vector<explore::CollisionEvent>& list) {
    o << "  \"" << key << "\": [";
    for (std::size_t i = 0; i < list.size() && i < 100; ++i) {
      const explore::CollisionEvent& c = list[i];
      o << (i ? ", " : "") << "{\"t_s\": " << num(c.t_s) << ", \"x\": " << num(c.from.x())
        << ", \"y\": " << num(c.from.y()) << ", \"to_x\": " << num(c.to.x())
        << ", \"to_y\": " << num(c.to.y()) << ", \"reason\": " << quoted(c.reason)
        << ", \"kind\": " << quoted(world::toString(c.kind)) << "}";
    }
    o << "],\n";
  };
  events("collision_events", r.collisions);
  events("scan_hole_refusal_events", r.scan_hole_refusals);
  o << "  \"given_up_frontiers\": [";
  for (std::size_t i = 0; i < r.given_up_frontiers.size() && i < 100; ++i) {
    const explore::GivenUpFrontier& g = r.given_up_frontiers[i];
    o << (i ? ", " : "") << "{\"t_s\": " << num(g.t_s) << ", \"x\": " << num(g.at.x())
      << ", \"y\": " << num(g.at.y()) << ", \"frontiers\": " << g.frontiers
      << ", \"reason\": " << quoted(g.reason) << "}";
  }
  o << "],\n";
  o << "  \"frontiers_left\": " << r.frontiers_left << ",\n";
  // Wall-clock figures: the only part that differs between two runs of one config and seed.
  const double sim_speed = r.wall_s > 0.0 ? r.sim_time_s / r.wall_s : 0.0;
  o << "  \"wall\": {\n";
  o << "    \"total_s\": " << fixed(r.wall_s, 3) << ",\n";
  o << "    \"sim_speed\": " << fixed(sim_speed, 2) << ",\n";
  const std::pair<const char*, double PhaseTimes::*> phases[] = {
      {"scan_ms", &PhaseTimes::scan_ms},
      {"tree_ms", &PhaseTimes::tree_ms},
      {"hull_ms", &PhaseTimes::hull_ms},
      {"gain_ms", &PhaseTimes::gain_ms},
      {"final_gain_ms", &PhaseTimes::final_gain_ms},
      {"shadow_gain_ms", &PhaseTimes::shadow_gain_ms},
      {"selection_ms", &PhaseTimes::selection_ms},
      {"global_ms", &PhaseTimes::global_ms}};
  for (std::size_t i = 0; i < std::size(phases); ++i) {
    o << "    \"" << phases[i].first << "\": " << phaseStats(r, phases[i].second)
      << (i + 1 < std::size(phases) ? ",\n" : "\n");
  }
  o << "  }\n}\n";
  return o.str();
}

std::string coverageCsv(const explore::ExploreResult& r) {
  std::ostringstream o;
  o << "t_s,observed,floor,explored_volume_m3,distance_m,graph_reach";
  // A world of several storeys adds each storey's observed coverage and graph reach.
  const std::size_t storeys =
      r.coverage_samples.empty() ? 0 : r.coverage_samples.front().storey_observed.size();
  for (std::size_t k = 0; k < storeys; ++k) {
    o << ",observed_storey_" << k << ",graph_reach_storey_" << k;
  }
  o << '\n';
  for (const explore::CoverageSample& s : r.coverage_samples) {
    o << fixed(s.t_s, 2) << ',' << fixed(s.observed, 6) << ',' << fixed(s.floor, 6) << ','
      << fixed(s.explored_volume_m3, 3) << ',' << fixed(s.distance_m, 3) << ','
      << fixed(s.graph_reach, 6);
    for (std::size_t k = 0; k < storeys && k < s.storey_observed.size(); ++k) {
      o << ',' << fixed(s.storey_observed[k], 6) << ',' << fixed(s.storey_graph_reach[k], 6);
    }
    o << '\n';
  }
  return o.str();
}

std::string trajectoryCsv(const explore::ExploreResult& r, const std::vector<int>& storeys) {
  const bool with_storey = !storeys.empty();
  std::ostringstream o;
  o << "t_s,x,y,z,yaw,stage" << (with_storey ? ",storey" : "") << '\n';
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const explore::TrajectorySample& s = r.trajectory[k];
    o << fixed(s.t_s, 2) << ',' << fixed(s.sensor.x(), 4) << ',' << fixed(s.sensor.y(), 4) << ','
      << fixed(s.sensor.z(), 4) << ',' << fixed(s.yaw, 4) << ',' << explore::toString(s.stage);
    if (with_storey) o << ',' << (k < storeys.size() ? storeys[k] : -1);
    o << '\n';
  }
  return o.str();
}

std::string iterationsCsv(const explore::ExploreResult& r) {
  std::ostringstream o;
  o << "iteration,t_s,stage,nodes,edges,failures_occupied,failures_unknown,"
       "failures_beyond_window,carried_vch,best_node,best_gain_m3,best_score,outcome,frontiers\n";
  for (const explore::IterationRecord& it : r.iterations) {
    o << it.iteration << ',' << fixed(it.t_s, 2) << ',' << explore::toString(it.stage) << ','
      << it.nodes << ',' << it.edges << ',' << it.failures[1] << ',' << it.failures[2] << ','
      << it.failures[3] << ',' << it.carried_vch << ',' << it.best_node << ','
      << fixed(it.best_gain_m3, 4) << ',' << fixed(it.best_score, 6) << ','
      << explore::toString(it.outcome) << ',' << it.frontiers << '\n';
  }
  return o.str();
}

std::string phaseTimesCsv(const explore::ExploreResult& r) {
  std::ostringstream o;
  o << "iteration,scan_ms,tree_ms,hull_ms,gain_ms,final_gain_ms,shadow_gain_ms,selection_ms,"
       "global_ms\n";
  for (const explore::IterationRecord& it : r.iterations) {
    const explore::PhaseTimes& w = it.wall;
    o << it.iteration << ',' << fixed(w.scan_ms, 3) << ',' << fixed(w.tree_ms, 3) << ','
      << fixed(w.hull_ms, 3) << ',' << fixed(w.gain_ms, 3) << ',' << fixed(w.final_gain_ms, 3)
      << ',' << fixed(w.shadow_gain_ms, 3) << ',' << fixed(w.selection_ms, 3) << ','
      << fixed(w.global_ms, 3) << '\n';
  }
  return o.str();
}

std::string rasterJson(const world::GroundTruth& truth) {
  const world::DenseGrid& g = truth.grid();
  const Aabb b = g.bounds();
  std::ostringstream o;
  o << "{\"origin\": [" << num(b.min.x()) << ", " << num(b.min.y())
    << "], \"resolution\": " << num(g.resolution()) << ", \"width\": " << g.dims().x()
    << ", \"height\": " << g.dims().y() << "}\n";
  return o.str();
}

void writeSnapshot(const std::string& dir, const explore::SnapshotView& v,
                   const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                   const map::RobotConfig& robot, const std::string& method) {
  fs::create_directories(dir);
  const auto path = [&dir](const std::string& name) { return (fs::path(dir) / name).string(); };
  const bool storeys = floor.storeys.size() > 1;
  const int robot_storey = world::storeyUnder(truth, floor, v.sensor, robot.sensor_height);
  // Several storeys: the snapshot shows the robot's storey (its nearest storey by mean ground
  // when it stands off the reachable floor, on a ramp's edge say); every storey's map is written
  // too, for the plotting script's storey selector.
  int shown = robot_storey;
  if (storeys && shown < 0) {
    const double ground = v.sensor.z() - robot.sensor_height;
    shown = 0;
    for (std::size_t k = 1; k < floor.storeys.size(); ++k) {
      if (std::abs(floor.storeys[k].mean_ground - ground) <
          std::abs(floor.storeys[shown].mean_ground - ground)) {
        shown = static_cast<int>(k);
      }
    }
  }
  std::ostringstream js;
  js << "{\"iteration\": " << v.record.iteration << ", \"t_s\": " << num(v.record.t_s)
     << ", \"robot\": [" << num(v.sensor.x()) << ", " << num(v.sensor.y()) << ", "
     << num(v.sensor.z()) << ", " << num(v.yaw) << "], \"method\": " << quoted(method)
     << ", \"best_node\": " << v.ranking.best << ", \"window\": [" << num(v.window.min.x()) << ", "
     << num(v.window.min.y()) << ", " << num(v.window.max.x()) << ", " << num(v.window.max.y())
     << "]";
  if (storeys) js << ", \"storey\": " << shown << ", \"storeys\": " << floor.storeys.size();
  js << "}\n";
  writeFileAtomic(path("snapshot.json"), js.str());
  const hull::StoreyBand band(v.tree, v.storey_band_m);
  std::ostringstream nodes;
  nodes << "node,x,y,z,parent,graph_gain_m3,unknown_gain_m3,score" << (storeys ? ",storey" : "")
        << '\n';
  for (std::size_t i = 0; i < v.tree.nodes.size(); ++i) {
    const TreeNode& n = v.tree.nodes[i];
    const double g = i < v.graph_gain.size() ? v.graph_gain[i] : 0.0;
    const double u = i < v.unknown_gain.size() ? v.unknown_gain[i] : 0.0;
    const double s = i < v.ranking.score.size() ? v.ranking.score[i] : 0.0;
    nodes << i << ',' << fixed(n.position.x(), 4) << ',' << fixed(n.position.y(), 4) << ','
          << fixed(n.position.z(), 4) << ',' << n.parent << ',' << fixed(g, 4) << ',' << fixed(u, 4)
          << ',' << fixed(s, 6);
    if (storeys) {
      nodes << ',' << world::storeyUnder(truth, floor, n.position, robot.sensor_height);
    }
    nodes << '\n';
  }
  writeFileAtomic(path("nodes.csv"), nodes.str());
  std::ostringstream edges;
  edges << "a,b\n";
  for (const auto& [a, b] : v.tree.edges) edges << a << ',' << b << '\n';
  writeFileAtomic(path("edges.csv"), edges.str());
  std::ostringstream vch;
  vch << "x,y,label,carried,in_band\n";
  for (const TreeNode& n : v.tree.nodes) {
    vch << fixed(n.position.x(), 4) << ',' << fixed(n.position.y(), 4) << ",successful,0,"
        << (band.contains(n.position) ? 1 : 0) << '\n';
  }
  for (const ExpansionFailure& f : v.tree.failures) {
    vch << fixed(f.position.x(), 4) << ',' << fixed(f.position.y(), 4) << ',' << toString(f.label)
        << ',' << (f.parent < 0 ? 1 : 0) << ',' << (band.contains(f.position) ? 1 : 0) << '\n';
  }
  writeFileAtomic(path("vch.csv"), vch.str());
  std::ostringstream hull;
  hull << "x,y,label,passable\n";
  for (std::size_t i = 0; i < v.hull.size(); ++i) {
    const Vec2 p = v.hull.vertices[i] + v.frame_origin.head<2>();
    hull << fixed(p.x(), 4) << ',' << fixed(p.y(), 4) << ',' << toString(v.hull.labels[i]) << ','
         << (v.hull.passable(i) ? 1 : 0) << '\n';
  }
  writeFileAtomic(path("hull.csv"), hull.str());
  if (!storeys) {
    io::writePng(path("map.png"), mapRaster(truth, floor, v.map, robot));
    return;
  }
  // Each storey's map once; map.png is the shown storey's.
  for (std::size_t k = 0; k < floor.storeys.size(); ++k) {
    const io::RgbImage img = mapRaster(truth, floor, v.map, robot, static_cast<int>(k));
    io::writePng(path("map_storey_" + std::to_string(k) + ".png"), img);
    if (static_cast<int>(k) == shown) io::writePng(path("map.png"), img);
  }
}

}  // namespace gg::explore
