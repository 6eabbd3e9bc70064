#ifndef GG_TESTS_PLANNERS_GOAL_PROBLEMS_H_
#define GG_TESTS_PLANNERS_GOAL_PROBLEMS_H_

// Random goal-directed planning problems for ExplorationRRG's goal mode and OMPL's RRT on the
// same queries with the same checker: the acceptance test (tests/planners/test_goal_mode.cpp)
// and the timing benchmark (benchmarks/bench_planner.cpp) share them.

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "planners/grid_world.h"
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

namespace gg::test {

/// One family of queries: a space with obstacles, and start/goal pairs in free space.
struct GoalProblem {
  std::string name;
  ompl::base::StateSpacePtr space;
  std::function<bool(const ompl::base::State*)> valid;
  std::vector<std::pair<std::vector<double>, std::vector<double>>> queries;
};

/// A disc (2-D) or ball (3-D) obstacle.
struct Ball {
  std::vector<double> centre;
  double radius = 0.0;
};

inline bool outsideBalls(const std::vector<Ball>& balls, const double* v) {
  for (const Ball& b : balls) {
    double d2 = 0.0;
    for (std::size_t i = 0; i < b.centre.size(); ++i)
      d2 += (v[i] - b.centre[i]) * (v[i] - b.centre[i]);
    if (d2 < b.radius * b.radius) return false;
  }
  return true;
}

inline std::vector<Ball> randomBalls(std::mt19937& rng, int count, int dim, double size,
                                     double r_min, double r_max) {
  std::uniform_real_distribution<double> pos(0.0, size), rad(r_min, r_max);
  std::vector<Ball> balls(static_cast<std::size_t>(count));
  for (Ball& b : balls) {
    for (int i = 0; i < dim; ++i) b.centre.push_back(pos(rng));
    b.radius = rad(rng);
  }
  return balls;
}

/// `n` start/goal pairs of free states drawn with `draw` (which fills one state's values).
inline void addQueries(GoalProblem& p, std::mt19937& rng, int n,
                       const std::function<std::vector<double>(std::mt19937&)>& draw) {
  const auto freeState = [&] {
    ompl::base::ScopedState<> s(p.space);
    for (;;) {
      const std::vector<double> v = draw(rng);
      s = v;
      if (p.valid(s.get())) return v;
    }
  };
  for (int i = 0; i < n; ++i) {
    std::vector<double> a = freeState();
    std::vector<double> b = freeState();
    p.queries.emplace_back(std::move(a), std::move(b));
  }
}

/// A RealVectorStateSpace(2) problem over [0, size]^2 with uniformly drawn queries.
inline GoalProblem planarProblem(const std::string& name, double size,
                                 std::function<bool(const double*)> free_xy, int queries,
                                 std::mt19937& rng) {
  GoalProblem p;
  p.name = name;
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, size);
  p.space = space;
  p.valid = [free_xy](const ompl::base::State* s) {
    return free_xy(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  };
  std::uniform_real_distribution<double> u(0.0, size);
  addQueries(p, rng, queries, [&u](std::mt19937& r) { return std::vector<double>{u(r), u(r)}; });
  return p;
}

/// 2-D: 40 random discs (radius 0.5-1.5 m) in a 20 m square.
inline GoalProblem circles2d(int queries, unsigned seed) {
  std::mt19937 rng(seed);
  const std::vector<Ball> balls = randomBalls(rng, 40, 2, 20.0, 0.5, 1.5);
  return planarProblem(
      "circles2d", 20.0, [balls](const double* v) { return outsideBalls(balls, v); }, queries, rng);
}

/// 2-D maze: the conformance tests' 15 x 15 grid world.
inline GoalProblem maze2d(int queries, unsigned seed) {
  std::mt19937 rng(seed);
  const GridWorld world = conformanceWorld();
  return planarProblem(
      "maze2d", 15.0, [world](const double* v) { return world.free(v[0], v[1]); }, queries, rng);
}

/// R^3: 60 random balls (radius 0.5-1.5 m) in a 10 m cube.
inline GoalProblem balls3d(int queries, unsigned seed) {
  std::mt19937 rng(seed);
  GoalProblem p;
  p.name = "balls3d";
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
  space->setBounds(0.0, 10.0);
  p.space = space;
  const std::vector<Ball> balls = randomBalls(rng, 60, 3, 10.0, 0.5, 1.5);
  p.valid = [balls](const ompl::base::State* s) {
    return outsideBalls(balls, s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  };
  std::uniform_real_distribution<double> u(0.0, 10.0);
  addQueries(p, rng, queries, [&u](std::mt19937& r) {
    return std::vector<double>{u(r), u(r), u(r)};
  });
  return p;
}

/// SE2: the 2-D discs with a heading; goals have random headings.
inline GoalProblem circlesSE2(int queries, unsigned seed) {
  std::mt19937 rng(seed);
  GoalProblem p;
  p.name = "circlesSE2";
  auto space = std::make_shared<ompl::base::SE2StateSpace>();
  ompl::base::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(20.0);
  space->setBounds(b);
  p.space = space;
  const std::vector<Ball> balls = randomBalls(rng, 40, 2, 20.0, 0.5, 1.5);
  p.valid = [balls](const ompl::base::State* s) {
    const auto* se2 = s->as<ompl::base::SE2StateSpace::StateType>();
    const double v[2] = {se2->getX(), se2->getY()};
    return outsideBalls(balls, v);
  };
  std::uniform_real_distribution<double> u(0.0, 20.0), yaw(-M_PI, M_PI);
  addQueries(p, rng, queries, [&](std::mt19937& r) {
    return std::vector<double>{u(r), u(r), yaw(r)};
  });
  return p;
}

/// A SimpleSetup for the problem with `planner`; goals are reached within `threshold`.
inline std::shared_ptr<ompl::geometric::SimpleSetup> goalSetup(
    const GoalProblem& p, const ompl::base::PlannerAllocator& planner) {
  auto ss = std::make_shared<ompl::geometric::SimpleSetup>(p.space);
  ss->setStateValidityChecker(p.valid);
  ss->setPlanner(planner(ss->getSpaceInformation()));
  ss->setup();
  return ss;
}

/// The outcome of one query.
struct QueryOutcome {
  bool exact = false;
  double seconds = 0.0;
};

inline QueryOutcome runQuery(ompl::geometric::SimpleSetup& ss, const std::vector<double>& start,
                             const std::vector<double>& goal, double time_limit,
                             double threshold = 1e-3) {
  ss.clear();
  ompl::base::ScopedState<> a(ss.getStateSpace()), b(ss.getStateSpace());
  a = start;
  b = goal;
  ss.setStartAndGoalStates(a, b, threshold);
  const auto t0 = std::chrono::steady_clock::now();
  const ompl::base::PlannerStatus status = ss.solve(time_limit);
  QueryOutcome out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
  return out;
}

}  // namespace gg::test

#endif  // GG_TESTS_PLANNERS_GOAL_PROBLEMS_H_
