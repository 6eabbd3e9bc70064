#ifndef GG_BENCH_PLANNER_BENCH_CONFIG_H_
#define GG_BENCH_PLANNER_BENCH_CONFIG_H_

#include <string>
#include <vector>

namespace gg::bench {

/// A planner run-time benchmark (`graphgain bench planner --config FILE`): saved planning
/// problems run through ompl::tools::Benchmark over planner configurations.
struct PlannerBenchConfig {
  std::string name = "planner";
  /// Exploration configs holding the robot, map, planner, gain and hull settings; each problem
  /// uses the one whose file hash it recorded (paths resolved relative to the bench file).
  std::vector<std::string> explore_configs;
  /// Problem folders, or folders holding problem folders (resolved like explore_configs);
  /// `--problems` adds more.
  std::vector<std::string> problems;
  /// Planner configurations: graph_gain and unknown_gain (ExplorationRRG deciding with that
  /// gain), rrt, rrt_connect, prm (OMPL's, to the problem's viewpoint as a goal).
  std::vector<std::string> planners = {"graph_gain", "unknown_gain", "rrt", "rrt_connect", "prm"};
  int runs = 10;                    ///< Runs per planner and problem.
  double time_limit_s = 2.0;        ///< Benchmark::Request::maxTime per run.
  double memory_limit_mb = 4096;    ///< Benchmark::Request::maxMem per run.
  double goal_tolerance_m = 0.5;    ///< The stock planners' goal: within this of the viewpoint.
  unsigned seed = 1;                ///< OMPL's global seed and the base of ExplorationRRG's seeds.
  double progress_period_s = 0.05;  ///< Benchmark::Request::timeBetweenUpdates.

  /// The planner names the benchmark knows, in the order above.
  static const std::vector<std::string>& knownPlanners();
  /// @throws ConfigError listing every invalid value.
  void validate() const;
};

}  // namespace gg::bench

#endif  // GG_BENCH_PLANNER_BENCH_CONFIG_H_
