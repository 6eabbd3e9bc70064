#include "gg/config/planner_bench_loader.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "yaml_reader.h"

#include "gg/common/error.h"
#include "gg/config/explore_loader.h"

namespace gg::config {

namespace fs = std::filesystem;

namespace {

std::string resolve(const fs::path& dir, const std::string& p) {
  const fs::path path(p);
  return (path.is_absolute() ? path : dir / path).lexically_normal().string();
}

unsigned wholeNumber(YamlMap& m, const std::string& key, unsigned fallback) {
  return static_cast<unsigned>(m.whole(key, fallback, 0, 4294967295LL));
}

PointLabel parseLabel(YamlMap& m, const std::string& text) {
  for (PointLabel l : {PointLabel::kSuccessful, PointLabel::kOccupied, PointLabel::kUnknown,
                       PointLabel::kBeyondWindow}) {
    if (text == toString(l)) return l;
  }
  m.fail("label", "'" + text + "' is not successful, occupied, unknown or beyond_window");
}

}  // namespace

bench::PlannerBenchConfig loadPlannerBench(const std::string& path) {
  YamlMap top(loadYamlFile(path), path, "");
  bench::PlannerBenchConfig c;
  const fs::path dir = fs::absolute(path).parent_path();
  c.name = top.string("name", fs::path(path).stem().string());
  if (!top.has("explore_configs")) {
    top.fail("explore_configs", "is required (the explore configs the problems were saved with)");
  }
  for (const std::string& e : top.strings("explore_configs", {})) {
    c.explore_configs.push_back(resolve(dir, e));
  }
  for (const std::string& p : top.strings("problems", {})) c.problems.push_back(resolve(dir, p));
  c.planners = top.strings("planners", c.planners);
  // Out-of-range run counts are left to the config's own validation (which names the limits).
  c.runs = static_cast<int>(
      std::clamp<long long>(top.whole("runs", c.runs, std::numeric_limits<long long>::min() / 2,
                                      std::numeric_limits<long long>::max() / 2),
                            -1, 1000000000));
  c.time_limit_s = top.number("time_limit_s", c.time_limit_s);
  c.memory_limit_mb = top.number("memory_limit_mb", c.memory_limit_mb);
  c.goal_tolerance_m = top.number("goal_tolerance_m", c.goal_tolerance_m);
  c.seed = wholeNumber(top, "seed", c.seed);
  c.progress_period_s = top.number("progress_period_s", c.progress_period_s);
  top.finish();
  try {
    c.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  for (const std::string& e : c.explore_configs) {
    if (!fs::exists(e)) {
      throw InputError(path + ": explore_configs: '" + e + "' does not exist");
    }
    loadExploreFile(e);
  }
  return c;
}

bench::PlannerProblem loadPlannerProblem(const std::string& dir) {
  const std::string path = (fs::path(dir) / "problem.yaml").string();
  YamlMap top(loadYamlFile(path), path, "");
  bench::PlannerProblem p;
  p.world = top.string("world", "");
  p.config_file = top.string("config_file", "");
  const std::string hash = top.string("config_hash", "");
  std::size_t used = 0;
  try {
    p.config_hash = std::stoull(hash, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (hash.empty() || used != hash.size()) top.fail("config_hash", "expects a hexadecimal hash");
  if (top.has("settings")) {
    YamlMap settings = top.map("settings");
    for (const std::string& key : settings.keys()) {
      p.settings.emplace_back(key, settings.string(key, ""));
    }
    settings.finish();
  }
  p.method = top.string("method", "");
  p.seed = wholeNumber(top, "seed", p.seed);
  p.iteration = static_cast<int>(wholeNumber(top, "iteration", 0));
  p.sim_time_s = top.number("sim_time_s");
  p.sensor = top.vec3("sensor");
  p.yaw = top.number("yaw");
  p.ground_z = top.number("ground_z");
  YamlMap b = top.map("bounds");
  p.bounds.min = b.vec3("min");
  p.bounds.max = b.vec3("max");
  b.finish();
  p.window_half = top.vec3("window_half");
  p.frame_origin = top.vec3("frame_origin");
  p.resolution = top.number("resolution");
  p.map_file = top.string("map", p.map_file);
  if (top.has("exploration_direction")) {
    p.exploration_direction = top.vec2("exploration_direction");
  }
  if (top.has("viewpoint")) p.viewpoint = top.vec3("viewpoint");
  p.seeds = top.vec3s("seeds");
  top.forEach("carried_vch", [&p](YamlMap& m) {
    VchPoint c;
    c.position = m.vec3("position");
    c.label = parseLabel(m, m.string("label", ""));
    p.carried_vch.push_back(c);
  });
  top.finish();
  try {
    p.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  const fs::path map = fs::path(dir) / p.map_file;
  if (!fs::exists(map)) throw InputError(path + ": map: '" + map.string() + "' does not exist");
  return p;
}

std::vector<std::string> findPlannerProblems(const std::vector<std::string>& roots) {
  std::vector<std::string> out;
  for (const std::string& root : roots) {
    if (!fs::is_directory(root)) {
      throw InputError("problems: '" + root + "' is not a directory");
    }
    std::vector<std::string> found;
    if (fs::exists(fs::path(root) / "problem.yaml")) {
      found.push_back(root);
    } else {
      for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_regular_file() && e.path().filename() == "problem.yaml") {
          found.push_back(e.path().parent_path().string());
        }
      }
      std::sort(found.begin(), found.end());
    }
    if (found.empty()) throw InputError("problems: '" + root + "' holds no problem.yaml");
    out.insert(out.end(), found.begin(), found.end());
  }
  return out;
}

}  // namespace gg::config
