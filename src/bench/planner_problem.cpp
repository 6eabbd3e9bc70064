#include "gg/bench/planner_problem.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "gg/common/config_checks.h"

namespace gg::bench {

namespace {

// 17 significant digits: a double written and read back is the same double.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i > 0 ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string vec3(const Vec3& v) { return vec(v.data(), 3); }

bool finite(const Vec3& v) { return v.allFinite(); }

// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::string PlannerProblem::name() const {
  char buf[48];
  std::snprintf(buf, sizeof buf, "_s%u_it%05d", seed, iteration);
  return world + "_" + method + buf;
}

void PlannerProblem::validate() const {
  ConfigChecker c("planner problem");
  c.word("world", world);
  c.require(method == "graph" || method == "unknown",
            "method: '" + method + "' is not graph or unknown");
  c.require(iteration >= 0, "iteration: must be >= 0");
  c.nonNegative("sim_time_s", sim_time_s);
  c.require(finite(sensor), "sensor: must be finite");
  c.finite("yaw", yaw);
  c.finite("ground_z", ground_z);
  c.require(finite(bounds.min) && finite(bounds.max) && (bounds.max - bounds.min).minCoeff() > 0.0,
            "bounds: must be finite with min < max on every axis");
  c.require(finite(window_half) && window_half.minCoeff() > 0.0,
            "window_half: must be finite and > 0 on every axis");
  c.require(finite(frame_origin), "frame_origin: must be finite");
  c.positive("resolution", resolution);
  for (const Vec3& s : seeds) {
    if (!finite(s)) {
      c.require(false, "seeds: holds a non-finite position");
      break;
    }
  }
  for (const VchPoint& p : carried_vch) {
    if (!finite(p.position)) {
      c.require(false, "carried_vch: holds a non-finite position");
      break;
    }
  }
  if (exploration_direction) {
    c.require(exploration_direction->allFinite(), "exploration_direction: must be finite");
  }
  if (viewpoint) c.require(finite(*viewpoint), "viewpoint: must be finite");
  c.require(!map_file.empty(), "map: must name the map file");
  c.throwIfAny();
}

std::string plannerProblemYaml(const PlannerProblem& p) {
  std::ostringstream os;
  os << "# A local planning problem saved by graphgain explore --save-snapshots, read by\n"
        "# graphgain bench planner. World frame, metres; map.bt is in the map frame\n"
        "# (world = map + frame_origin).\n";
  os << "world: " << p.world << "\n";
  os << "config_file: " << quoted(p.config_file) << "\n";
  os << "config_hash: \"" << std::hex << p.config_hash << std::dec << "\"\n";
  if (!p.settings.empty()) {
    os << "settings:\n";
    for (const auto& [key, value] : p.settings) os << "  " << key << ": " << quoted(value) << "\n";
  }
  os << "method: " << p.method << "\n";
  os << "seed: " << p.seed << "\n";
  os << "iteration: " << p.iteration << "\n";
  os << "sim_time_s: " << num(p.sim_time_s) << "\n";
  os << "sensor: " << vec3(p.sensor) << "\n";
  os << "yaw: " << num(p.yaw) << "\n";
  os << "ground_z: " << num(p.ground_z) << "\n";
  os << "bounds: {min: " << vec3(p.bounds.min) << ", max: " << vec3(p.bounds.max) << "}\n";
  os << "window_half: " << vec3(p.window_half) << "\n";
  os << "frame_origin: " << vec3(p.frame_origin) << "\n";
  os << "resolution: " << num(p.resolution) << "\n";
  os << "map: " << p.map_file << "\n";
  if (p.exploration_direction) {
    os << "exploration_direction: " << vec(p.exploration_direction->data(), 2) << "\n";
  }
  if (p.viewpoint) os << "viewpoint: " << vec3(*p.viewpoint) << "\n";
  os << "seeds:" << (p.seeds.empty() ? " []" : "") << "\n";
  for (const Vec3& s : p.seeds) os << "  - " << vec3(s) << "\n";
  os << "carried_vch:" << (p.carried_vch.empty() ? " []" : "") << "\n";
  for (const VchPoint& c : p.carried_vch) {
    os << "  - {position: " << vec3(c.position) << ", label: " << toString(c.label) << "}\n";
  }
  return os.str();
}

}  // namespace gg::bench
