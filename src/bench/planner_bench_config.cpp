#include "gg/bench/planner_bench_config.h"

#include <algorithm>
#include <set>

#include "gg/common/config_checks.h"

namespace gg::bench {

const std::vector<std::string>& PlannerBenchConfig::knownPlanners() {
  static const std::vector<std::string> names = {"graph_gain", "unknown_gain", "rrt", "rrt_connect",
                                                 "prm"};
  return names;
}

void PlannerBenchConfig::validate() const {
  ConfigChecker c("planner benchmark");
  c.word("name", name);
  if (explore_configs.empty()) c.require(false, "explore_configs: lists no explore config");
  if (planners.empty()) c.require(false, "planners: lists no planner");
  std::set<std::string> seen;
  const std::vector<std::string>& known = knownPlanners();
  for (const std::string& p : planners) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      c.require(false, "planners: '" + p +
                           "' is not one of graph_gain, unknown_gain, rrt, rrt_connect, prm");
    }
    if (!seen.insert(p).second) c.require(false, "planners: '" + p + "' is listed twice");
  }
  c.require(runs >= 1 && runs <= 100000, "runs: must be a whole number in [1, 100000]");
  c.positive("time_limit_s", time_limit_s);
  c.positive("memory_limit_mb", memory_limit_mb);
  c.positive("goal_tolerance_m", goal_tolerance_m);
  c.positive("progress_period_s", progress_period_s);
  c.throwIfAny();
}

}  // namespace gg::bench
