#ifndef GG_PLANNERS_PROBLEM_BENCHMARK_H_
#define GG_PLANNERS_PROBLEM_BENCHMARK_H_

#include <memory>
#include <string>
#include <vector>

#include "gg/bench/planner_bench_config.h"
#include "gg/bench/planner_problem.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/local_stage.h"

namespace gg::planners {

/// Everything one saved problem needs to be benchmarked.
struct ProblemBenchmarkInput {
  const bench::PlannerProblem* problem = nullptr;
  /// The problem's map (problem->map_file loaded in its frame) and a classifier on it; both
  /// must outlive the call.
  const map::OccupancyMap* map = nullptr;
  std::shared_ptr<map::StateClassifier> classifier;
  /// The exploration config's planner parameters, gain and hull (the gain's method is set per
  /// planner configuration).
  LocalStageConfig local;
  double robot_radius = 0.0;  ///< An experiment parameter.
  bench::PlannerBenchConfig bench;
  std::string version;  ///< The log's first-line version word (graphgain's and OMPL's).
};

/// What benchmarkProblem() produced.
struct ProblemBenchmarkResult {
  std::string log;  ///< OMPL's benchmark log, version line filled in.
  /// Stock planners left out because the problem has no viewpoint to reach.
  std::vector<std::string> skipped;
  int planners = 0;
};

/// Runs one saved planning problem through ompl::tools::Benchmark: a 2-D state space (x, y over
/// the problem's bounds; the terrain decides the height, the classifier searches the ground
/// near the problem's ground_z) with graphgain's validity checker and motion validator for
/// every planner; the start is the robot's position; the goal is the problem's viewpoint
/// (within goal_tolerance_m), which ExplorationRRG ignores (its ranker picks the target). Before
/// every run each ExplorationRRG gets the problem's seeds, carried V_ch, exploration direction
/// and a seed of its own (bench.seed + run index); after it, the post-run event adds the hull,
/// gain, ranking and tree (run time minus rankings) times (s), rankings, best gain (m^3), best
/// score, hull vertices and the distance of the chosen node to the saved viewpoint. Planner names:
/// ExplorationRRG_GraphGain, ExplorationRRG_UnknownGain, RRT, RRTConnect, PRM. Call
/// ompl::RNG::setSeed() once per process before the first ompl::RNG exists (before the first
/// stock planner, GNAT or 3-D RealVector space setup) for repeatable stock runs.
/// @throws ConfigError on a malformed planner parameter.
ProblemBenchmarkResult benchmarkProblem(const ProblemBenchmarkInput& input);

}  // namespace gg::planners

#endif  // GG_PLANNERS_PROBLEM_BENCHMARK_H_
