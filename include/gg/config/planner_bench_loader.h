#ifndef GG_CONFIG_PLANNER_BENCH_LOADER_H_
#define GG_CONFIG_PLANNER_BENCH_LOADER_H_

#include <string>
#include <vector>

#include "gg/bench/planner_bench_config.h"
#include "gg/bench/planner_problem.h"

namespace gg::config {

/// Loads a planner benchmark (configs/bench/*.yaml): `explore_configs` (required), and
/// optionally `name`, `problems`, `planners`, `runs`, `time_limit_s`, `memory_limit_mb`,
/// `goal_tolerance_m`, `seed`, `progress_period_s`. Paths are relative to the file. Keys are
/// checked strictly and every explore config is loaded once.
/// @throws InputError (missing or malformed file) or ConfigError naming the file and the key.
bench::PlannerBenchConfig loadPlannerBench(const std::string& path);

/// Loads `<dir>/problem.yaml` (as plannerProblemYaml() writes it) and checks that its map file
/// exists. @throws InputError or ConfigError naming the file and the key.
bench::PlannerProblem loadPlannerProblem(const std::string& dir);

/// The problem folders under `roots`: a root holding problem.yaml is one, otherwise every
/// folder below it that holds one (sorted by path, so the order is the same on every machine).
/// @throws InputError naming a root that does not exist or holds no problem.
std::vector<std::string> findPlannerProblems(const std::vector<std::string>& roots);

}  // namespace gg::config

#endif  // GG_CONFIG_PLANNER_BENCH_LOADER_H_
