// ExplorationRRG with the gain module's ranker: the paper's Fig. 3 at planner level.
#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;

struct Outcome {
  ob::PlannerStatus status;
  double best_gain = 0.0;
  int best = -1;
};

// A fully observed 8 m x 8 m room; with `gap`, its east wall has a 2.4 m opening onto space
// that was never observed.
Outcome planInRoom(bool gap, gain::GainMethod method) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  map::OccupancyMap m{map::MapConfig()};
  test::makeObservedFloor(m, Vec2(-4.2, -4.2), Vec2(4.2, 4.2));
  const auto wall = [&](const Vec3& lo, const Vec3& hi) {
    test::fillBox(m, lo, hi, CellState::kOccupied);
  };
  wall(Vec3(-4.2, -4.2, 0.0), Vec3(4.2, -3.9, 2.4));
  wall(Vec3(-4.2, 3.9, 0.0), Vec3(4.2, 4.2, 2.4));
  wall(Vec3(-4.2, -4.2, 0.0), Vec3(-3.9, 4.2, 2.4));
  if (gap) {
    wall(Vec3(3.9, -4.2, 0.0), Vec3(4.2, -1.2, 2.4));
    wall(Vec3(3.9, 1.2, 0.0), Vec3(4.2, 4.2, 2.4));
    test::fillBox(m, Vec3(3.9, -1.2, -0.3), Vec3(4.2, 1.2, 2.4), CellState::kUnknown);
  } else {
    wall(Vec3(3.9, -4.2, 0.0), Vec3(4.2, 4.2, 2.4));
  }
  auto classifier = std::make_shared<map::StateClassifier>(m, map::RobotConfig());
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(-20.0, 20.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  installClassifier(si, classifier);
  si->setup();
  gain::GainConfig config;
  config.method = method;
  auto ranker = std::make_shared<GainRanker>(std::make_shared<gain::ExplorationRanker>(m, config));
  ExplorationRRG planner(si);
  planner.setMode(ExplorationRRG::Mode::kExploration);
  planner.setRanker(ranker);
  planner.setSeed(3);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  start = std::vector<double>{-2.0, 0.0, 0.75};
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<ExplorationGoal>(si));
  planner.setProblemDefinition(pdef);
  planner.setup();
  Outcome out;
  out.status = planner.solve(20.0);
  out.best = ranker->lastResult().best;
  if (out.best >= 0) out.best_gain = ranker->lastResult().volumetric_gain[out.best];
  return out;
}

TEST(GainRankerTest, ClosedRoomHasNoGraphGainAnOpeningHas) {
  const Outcome closed = planInRoom(false, gain::GainMethod::kGraph);
  EXPECT_EQ(closed.status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(closed.best, -1);
  const Outcome open = planInRoom(true, gain::GainMethod::kGraph);
  EXPECT_EQ(open.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(open.best_gain, 0.0);
}

TEST(GainRankerTest, UnknownGainAlsoSeesTheOpening) {
  EXPECT_EQ(planInRoom(true, gain::GainMethod::kUnknown).status, ob::PlannerStatus::EXACT_SOLUTION);
}

}  // namespace
}  // namespace gg::planners
