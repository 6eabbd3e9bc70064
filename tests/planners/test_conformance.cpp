// OMPL-style conformance of ExplorationRRG as an ordinary planner (after OMPL's
// tests/base/PlannerTest.h and tests/geometric/2d/2denvs.cpp, which Debian does not ship).
#include <chrono>
#include <string>

#include "planners/grid_world.h"
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Time.h>

#include "gg/planners/exploration_rrg.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::shared_ptr<og::SimpleSetup> gridSetup(const test::GridWorld& world) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  b.setLow(0, 0.0);
  b.setLow(1, 0.0);
  b.setHigh(0, world.width());
  b.setHigh(1, world.height());
  space->setBounds(b);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker(
      std::make_shared<test::GridChecker>(ss->getSpaceInformation(), world));
  ss->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
  ss->setPlanner(allocExplorationRRG(ss->getSpaceInformation()));
  return ss;
}

void setQuery(og::SimpleSetup& ss, double sx, double sy, double gx, double gy) {
  ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
  start[0] = sx;
  start[1] = sy;
  goal[0] = gx;
  goal[1] = gy;
  ss.setStartAndGoalStates(start, goal, 1e-3);
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class ConformanceTest : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(ConformanceTest, SolveClearSolveAndTinyTimeLimitsReturnPromptly) {
  auto ss = gridSetup(test::conformanceWorld());
  setQuery(*ss, 0.5, 0.5, 14.5, 14.5);
  EXPECT_TRUE(ss->solve(1.0));
  ss->clear();
  EXPECT_TRUE(ss->solve(1.0));
  EXPECT_TRUE(ss->solve(1.0));
  ss->clear();
  auto t0 = std::chrono::steady_clock::now();
  ss->getPlanner()->solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_LT(seconds(t0), 0.05);
  for (double limit : {0.001, 0.01, 0.1}) {
    ss->clear();
    t0 = std::chrono::steady_clock::now();
    ss->solve(limit);
    EXPECT_LT(seconds(t0), limit + 0.05) << "limit " << limit;
  }
}

TEST_F(ConformanceTest, CheckerAcceptingOnlyStartAndGoalDoesNotHang) {
  auto ss = gridSetup(test::conformanceWorld());
  ss->setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return (std::abs(v[0] - 0.5) < 1e-9 && std::abs(v[1] - 0.5) < 1e-9) ||
           (std::abs(v[0] - 14.5) < 1e-9 && std::abs(v[1] - 14.5) < 1e-9);
  });
  setQuery(*ss, 0.5, 0.5, 14.5, 14.5);
  const auto t0 = std::chrono::steady_clock::now();
  ss->solve(0.1);
  EXPECT_LT(seconds(t0), 0.3);
}

TEST_F(ConformanceTest, SolvesAtLeast95PercentOfGridQueriesWithValidPaths) {
  const test::GridWorld world = test::conformanceWorld();
  auto ss = gridSetup(world);
  ompl::RNG rng;
  rng.setLocalSeed(11);
  int solved = 0;
  const int queries = 100;
  const auto randomFree = [&](double& x, double& y) {
    do {
      x = rng.uniformReal(0.0, world.width());
      y = rng.uniformReal(0.0, world.height());
    } while (!world.free(x, y));
  };
  for (int q = 0; q < queries; ++q) {
    double sx, sy, gx, gy;
    randomFree(sx, sy);
    randomFree(gx, gy);
    ss->clear();
    setQuery(*ss, sx, sy, gx, gy);
    if (!ss->solve(1.0)) continue;
    ++solved;
    og::PathGeometric& path = ss->getSolutionPath();
    ASSERT_TRUE(path.check());
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
      ASSERT_TRUE(ss->getSpaceInformation()->checkMotion(path.getState(i), path.getState(i + 1)));
    }
  }
  EXPECT_GE(solved, 95);
}

TEST_F(ConformanceTest, WorksOnR3AndSE2WithPlainCheckers) {
  // R3: a box obstacle between start and goal.
  {
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-5.0, 5.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State* s) {
      const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return !(std::abs(v[0]) < 1.0 && std::abs(v[1]) < 3.0);
    });
    ss.setPlanner(allocExplorationRRG(ss.getSpaceInformation()));
    ob::ScopedState<> a(space), b(space);
    a = std::vector<double>{-3.0, 0.0, 0.0};
    b = std::vector<double>{3.0, 0.0, 0.0};
    ss.setStartAndGoalStates(a, b, 0.5);
    EXPECT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
  }
  // SE2.
  {
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-5.0);
    bounds.setHigh(5.0);
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State* s) {
      const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
      return !(std::abs(se2->getX()) < 1.0 && std::abs(se2->getY()) < 3.0);
    });
    ss.setPlanner(allocExplorationRRG(ss.getSpaceInformation()));
    ob::ScopedState<ob::SE2StateSpace> a(space), b(space);
    a->setXY(-3.0, 0.0);
    a->setYaw(0.0);
    b->setXY(3.0, 0.0);
    b->setYaw(1.0);
    ss.setStartAndGoalStates(a, b, 0.5);
    EXPECT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
  }
}

TEST_F(ConformanceTest, BadInputIsRejected) {
  auto ss = gridSetup(test::conformanceWorld());
  ob::PlannerPtr planner = ss->getPlanner();
  // A rejected value either throws (out of range, NaN) or fails to parse; it is never taken.
  const auto rejected = [&](const std::string& name, const std::string& value) {
    const std::string before = planner->params()[name].getValue();
    bool accepted = false;
    try {
      accepted = planner->params().setParam(name, value);
    } catch (const std::exception&) {  // ompl::Exception, or OMPL's failed number conversion
      accepted = false;
    }
    return !accepted && planner->params()[name].getValue() == before;
  };
  EXPECT_THROW(planner->params().setParam("window_half_x", "-1"), ompl::Exception);
  EXPECT_TRUE(rejected("window_half_x", "0"));
  EXPECT_TRUE(rejected("max_extension", "nan"));
  EXPECT_TRUE(rejected("max_extension", "inf"));
  EXPECT_TRUE(rejected("goal_bias", "2"));
  EXPECT_TRUE(rejected("connection_radius", "abc"));
  EXPECT_TRUE(planner->params().setParam("goal_bias", "0.1"));
  planner->params().setParam("min_extension", "2.0");
  planner->params().setParam("max_extension", "1.0");
  EXPECT_THROW(planner->setup(), ompl::Exception);

  auto ss2 = gridSetup(test::conformanceWorld());
  // A start inside the wall of row "..#########...." (y = 12.5).
  setQuery(*ss2, 5.5, 12.5, 14.5, 14.5);
  EXPECT_EQ(ss2->solve(0.1), ob::PlannerStatus::INVALID_START);
  // No start at all.
  ss2->getProblemDefinition()->clearStartStates();
  ss2->getPlanner()->clear();
  EXPECT_EQ(ss2->getPlanner()->solve(0.1), ob::PlannerStatus::INVALID_START);
}

}  // namespace
}  // namespace gg::planners
