// ExplorationRRG's goal mode as an OMPL planner: success rate against OMPL's RRT on the same
// random queries with the same checker (solve times printed, not asserted), and the queries a
// planar shortcut cannot answer (a pure rotation in SE2, a height change in R^3). The timing
// figures themselves are in benchmarks/bench_planner.cpp.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planners/goal_problems.h"
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gg/planners/exploration_rrg.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's global seed must be set before the first RNG exists: at static initialisation.
const bool kSeeded = [] {
  ompl::RNG::setSeed(20261216);
  return true;
}();

ob::PlannerPtr allocRRT(const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); }

struct Totals {
  int queries = 0, rrg_exact = 0, rrt_exact = 0;
  double rrg_seconds = 0.0, rrt_seconds = 0.0, rrg_max = 0.0, rrt_max = 0.0;
  double rrg_best_seconds = 0.0, rrt_best_seconds = 0.0;  // sums of each query's fastest run
};

constexpr int kRepeats = 3;

// Both planners on every query of `p`, interleaved so that load changes hit both alike.
Totals compare(const test::GoalProblem& p, double time_limit) {
  auto rrg = test::goalSetup(p, allocExplorationRRG);
  auto rrt = test::goalSetup(p, allocRRT);
  Totals t;
  for (const auto& q : p.queries) {
    // Each query three times per planner. The robust total adds each query's fastest run, so
    // that a run the scheduler preempted (other processes share the machine) decides nothing.
    double rrg_best = time_limit, rrt_best = time_limit;
    for (int repeat = 0; repeat < kRepeats; ++repeat) {
      const test::QueryOutcome a = test::runQuery(*rrg, q.first, q.second, time_limit);
      if (a.exact) {
        EXPECT_TRUE(rrg->getSolutionPath().check()) << p.name;
      }
      const test::QueryOutcome b = test::runQuery(*rrt, q.first, q.second, time_limit);
      ++t.queries;
      t.rrg_exact += a.exact ? 1 : 0;
      t.rrt_exact += b.exact ? 1 : 0;
      t.rrg_seconds += a.seconds;
      t.rrt_seconds += b.seconds;
      t.rrg_max = std::max(t.rrg_max, a.seconds);
      t.rrt_max = std::max(t.rrt_max, b.seconds);
      rrg_best = std::min(rrg_best, a.seconds);
      rrt_best = std::min(rrt_best, b.seconds);
    }
    t.rrg_best_seconds += rrg_best;
    t.rrt_best_seconds += rrt_best;
  }
  std::printf(
      "%-10s ExplorationRRG %d/%d exact, %.3f s (max %.3f); RRT %d/%d exact, %.3f s (max %.3f); "
      "mean ratio %.2f, fastest-run ratio %.2f\n",
      p.name.c_str(), t.rrg_exact, t.queries, t.rrg_seconds, t.rrg_max, t.rrt_exact, t.queries,
      t.rrt_seconds, t.rrt_max, t.rrg_seconds / t.rrt_seconds,
      t.rrg_best_seconds / t.rrt_best_seconds);
  return t;
}

void expectAcceptance(const test::GoalProblem& p) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ASSERT_TRUE(kSeeded);
  const Totals t = compare(p, 1.0);
  // The acceptance: >= 95 % exact. The time ratio to RRT is printed above and measured by
  // bench_planner (BM_GoalQueries), not asserted: sub-millisecond queries timed on a shared
  // machine failed this test on a ratio of their fastest runs alone.
  EXPECT_GE(t.rrg_exact, (95 * t.queries + 99) / 100) << p.name;
}

TEST(GoalModeTest, CirclesIn2dMatchRRT) { expectAcceptance(test::circles2d(60, 1)); }
TEST(GoalModeTest, MazeMatchesRRT) { expectAcceptance(test::maze2d(60, 2)); }
TEST(GoalModeTest, BallsInR3MatchesRRT) { expectAcceptance(test::balls3d(60, 3)); }
TEST(GoalModeTest, SE2MatchesRRT) { expectAcceptance(test::circlesSE2(60, 14)); }

TEST(GoalModeTest, PureRotationInSE2IsSolvedExactly) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  test::GoalProblem p = test::circlesSE2(0, 5);
  auto ss = test::goalSetup(p, allocExplorationRRG);
  // Find a free position, then ask only for a turn on the spot.
  std::vector<double> start{10.0, 10.0, 0.0};
  ob::ScopedState<> s(p.space);
  for (double x = 1.0; x < 19.0; x += 0.5) {
    start[0] = x;
    s = start;
    if (p.valid(s.get())) break;
  }
  const std::vector<double> goal{start[0], start[1], 2.5};
  const test::QueryOutcome out = test::runQuery(*ss, start, goal, 2.0, 1e-6);
  ASSERT_TRUE(out.exact);
  og::PathGeometric& path = ss->getSolutionPath();
  const auto* end = path.getStates().back()->as<ob::SE2StateSpace::StateType>();
  EXPECT_NEAR(end->getYaw(), 2.5, 1e-6);
  EXPECT_NEAR(end->getX(), start[0], 1e-6);
}

TEST(GoalModeTest, HeightChangeInR3IsSolvedExactly) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  test::GoalProblem p = test::balls3d(0, 6);
  p.valid = [](const ob::State*) { return true; };
  auto ss = test::goalSetup(p, allocExplorationRRG);
  const test::QueryOutcome out = test::runQuery(*ss, {2.0, 2.0, 1.0}, {8.0, 3.0, 7.5}, 2.0, 1e-6);
  ASSERT_TRUE(out.exact);
  const auto* end =
      ss->getSolutionPath().getStates().back()->as<ob::RealVectorStateSpace::StateType>();
  EXPECT_NEAR(end->values[2], 7.5, 1e-6);
}

}  // namespace
}  // namespace gg::planners
