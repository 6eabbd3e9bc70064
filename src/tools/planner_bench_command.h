#ifndef GG_TOOLS_PLANNER_BENCH_COMMAND_H_
#define GG_TOOLS_PLANNER_BENCH_COMMAND_H_

#include <string>
#include <vector>

namespace gg::tools {

/// Options of `graphgain bench planner`.
struct PlannerBenchOptions {
  std::string config;
  std::string out;
  std::vector<std::string> problems;  ///< Added to the config's.
  bool force = false;                 ///< Re-run problems that already have a log.
};

/// `graphgain bench planner`: every problem through ompl::tools::Benchmark, one log per problem
/// in `<out>/planner_logs/` (written when the problem is done, so an interrupted benchmark
/// keeps the finished problems and a re-run skips them), then `<out>/runtime.db` from all of
/// them. Returns the exit code.
int runPlannerBench(const PlannerBenchOptions& options);

}  // namespace gg::tools

#endif  // GG_TOOLS_PLANNER_BENCH_COMMAND_H_
