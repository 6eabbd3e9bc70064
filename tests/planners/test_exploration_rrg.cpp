// ExplorationRRG in exploration mode on hand-built maps: exact failure labels, PlannerData
// export, determinism and re-use of the previous graph.
#include <algorithm>

#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "gg/map/state_classifier.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;

// Scores nodes by their x coordinate, so the best node is known and positive on the +x side.
class XRanker : public ViewpointRanker {
 public:
  std::vector<double> scoreNodes(const ExplorationTree& tree) override {
    ++calls;
    std::vector<double> s;
    for (const TreeNode& n : tree.nodes) s.push_back(n.position.x());
    return s;
  }
  int calls = 0;
};

// An observed floor over x in [-6, 3), y in [-6, 6) with a wall face at x = 3.0; everything
// else is unobserved.
class ExplorationTest : public ::testing::Test {
 protected:
  ExplorationTest() : map_(map::MapConfig()) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    test::makeObservedFloor(map_, Vec2(-6.0, -6.0), Vec2(3.0, 6.0));
    test::fillBox(map_, Vec3(3.0, -6.0, 0.0), Vec3(3.6, 6.0, 2.4), CellState::kOccupied);
    classifier_ = std::make_shared<map::StateClassifier>(map_, map::RobotConfig());
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds b(3);
    b.setLow(-20.0);
    b.setHigh(20.0);
    space->setBounds(b);
    si_ = std::make_shared<ob::SpaceInformation>(space);
    installClassifier(si_, classifier_);
    si_->setup();
  }

  std::shared_ptr<ExplorationRRG> makePlanner(double window_half, const Vec3& start,
                                              std::uint32_t seed = 5) {
    auto planner = std::make_shared<ExplorationRRG>(si_);
    planner->setWindowHalfX(window_half);
    planner->setWindowHalfY(window_half);
    planner->setMode(ExplorationRRG::Mode::kExploration);
    planner->setRanker(ranker_);
    planner->setSeed(seed);
    pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<> s(si_->getStateSpace());
    s = std::vector<double>{start.x(), start.y(), start.z()};
    pdef_->addStartState(s);
    pdef_->setGoal(std::make_shared<ExplorationGoal>(si_));
    planner->setProblemDefinition(pdef_);
    planner->setup();
    return planner;
  }

  map::OccupancyMap map_;
  std::shared_ptr<map::StateClassifier> classifier_;
  ob::SpaceInformationPtr si_;
  ob::ProblemDefinitionPtr pdef_;
  std::shared_ptr<XRanker> ranker_ = std::make_shared<XRanker>();
};

TEST_F(ExplorationTest, WallGivesOccupiedAndUnobservedGivesUnknownFailures) {
  auto planner = makePlanner(15.0, Vec3(0.0, 0.0, 0.75));
  const ob::PlannerStatus status = planner->solve(10.0);
  EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  const ExplorationTree& tree = planner->getExplorationTree();
  const double r = map::RobotConfig().radius, step = classifier_->motionStep();
  int occupied = 0, unknown = 0;
  for (const ExpansionFailure& f : tree.failures) {
    ASSERT_NE(f.label, PointLabel::kBeyondWindow);  // the window is larger than the map
    if (f.label == PointLabel::kOccupied) {
      // The wall's face: the first sample whose body touches x = 3.0.
      EXPECT_GE(f.position.x(), 3.0 - r - 1e-9);
      EXPECT_LE(f.position.x(), 3.0 - r + step + 1e-9);
      ++occupied;
    } else {
      // The border of the observed region (footprint cells reach into unobserved space).
      const bool border =
          f.position.x() < -6.0 + r + 0.3 || std::abs(f.position.y()) > 6.0 - r - 0.3;
      EXPECT_TRUE(border) << f.position.transpose();
      ++unknown;
    }
    EXPECT_GE(f.parent, 0);
    EXPECT_GE(f.fraction, 0.0);
    EXPECT_LE(f.fraction, 1.0);
  }
  EXPECT_GT(occupied, 5);
  EXPECT_GT(unknown, 5);
  // The 9 m x 12 m observed region holds about 100 nodes at DSVP's spacing
  // (kDsvpMinVertexSpacing).
  EXPECT_GT(tree.nodes.size(), 60u);
}

TEST_F(ExplorationTest, WindowEdgeGivesBeyondWindowFailures) {
  auto planner = makePlanner(2.0, Vec3(0.0, 0.0, 0.75));
  planner->solve(10.0);
  const ExplorationTree& tree = planner->getExplorationTree();
  int beyond = 0;
  for (const ExpansionFailure& f : tree.failures) {
    if (f.label != PointLabel::kBeyondWindow) continue;
    ++beyond;
    const double m = std::max(std::abs(f.position.x()), std::abs(f.position.y()));
    EXPECT_GT(m, 2.0);
    EXPECT_LE(m, 2.0 + kDsvpMaxExtension + 1e-9);  // within one maximal extension of the edge
  }
  EXPECT_GT(beyond, 5);
  for (const TreeNode& n : tree.nodes) {
    EXPECT_LE(std::max(std::abs(n.position.x()), std::abs(n.position.y())), 2.0 + 1e-9);
  }
}

TEST_F(ExplorationTest, PlannerDataCarriesAllThreeLabelsAndCounts) {
  auto planner = makePlanner(4.0, Vec3(0.0, 3.0, 0.75));
  planner->solve(10.0);
  ob::PlannerData data(si_);
  planner->getPlannerData(data);
  int tags[4] = {0, 0, 0, 0};
  for (unsigned i = 0; i < data.numVertices(); ++i) ++tags[data.getVertex(i).getTag()];
  const ExplorationTree& tree = planner->getExplorationTree();
  EXPECT_EQ(static_cast<std::size_t>(tags[kNodeTag]), tree.nodes.size());
  EXPECT_GT(tags[kOccupiedFailureTag], 0);
  EXPECT_GT(tags[kUnknownFailureTag], 0);
  EXPECT_GT(tags[kBeyondWindowFailureTag], 0);
  EXPECT_EQ(data.properties["graph states INTEGER"], std::to_string(tree.nodes.size()));
  EXPECT_EQ(data.properties["expansion failures INTEGER"], std::to_string(tree.failures.size()));
  EXPECT_EQ(data.properties["occupied failures INTEGER"], std::to_string(tags[1]));
  EXPECT_EQ(data.properties["unknown failures INTEGER"], std::to_string(tags[2]));
  EXPECT_EQ(data.properties["beyond window failures INTEGER"], std::to_string(tags[3]));
  EXPECT_EQ(data.numStartVertices(), 1u);
  // Undirected graph: both directions, so the edge count is twice the graph's.
  EXPECT_EQ(data.numEdges(), 2 * tree.edges.size());
}

TEST_F(ExplorationTest, SolutionLeadsToTheBestScoredNodeAlongValidEdges) {
  auto planner = makePlanner(15.0, Vec3(0.0, 0.0, 0.75));
  planner->solve(10.0);
  const auto& scores = planner->getNodeScores();
  const auto path = pdef_->getSolutionPath();
  ASSERT_TRUE(path);
  const auto* end = path->as<ompl::geometric::PathGeometric>()->getStates().back();
  const double* v = end->as<ob::RealVectorStateSpace::StateType>()->values;
  EXPECT_DOUBLE_EQ(v[0], *std::max_element(scores.begin() + 1, scores.end()));
  EXPECT_TRUE(path->check());
  EXPECT_GE(ranker_->calls, 1);
  // The chosen viewpoint is PlannerData's one goal vertex, as RRT exports its goal motion.
  ob::PlannerData data(si_);
  planner->getPlannerData(data);
  ASSERT_EQ(data.numGoalVertices(), 1u);
  const ob::PlannerDataVertex& goal = data.getGoalVertex(0);
  EXPECT_EQ(goal.getTag(), kNodeTag);
  EXPECT_TRUE(si_->equalStates(goal.getState(), end));
}

TEST_F(ExplorationTest, ExplorationModeWithoutARankerAborts) {
  auto planner = makePlanner(6.0, Vec3(0.0, 0.0, 0.75));
  planner->setRanker(nullptr);
  EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::ABORT);
  EXPECT_FALSE(pdef_->hasSolution());
}

TEST_F(ExplorationTest, SameSeedSameGraphAndFailures) {
  auto a = makePlanner(6.0, Vec3(0.0, 0.0, 0.75), 42);
  a->solve(10.0);
  const ExplorationTree ta = a->getExplorationTree();
  auto b = makePlanner(6.0, Vec3(0.0, 0.0, 0.75), 42);
  b->solve(10.0);
  const ExplorationTree& tb = b->getExplorationTree();
  ASSERT_EQ(ta.nodes.size(), tb.nodes.size());
  ASSERT_EQ(ta.failures.size(), tb.failures.size());
  for (std::size_t i = 0; i < ta.nodes.size(); ++i) {
    EXPECT_EQ(ta.nodes[i].position, tb.nodes[i].position);
    EXPECT_EQ(ta.nodes[i].parent, tb.nodes[i].parent);
  }
  for (std::size_t i = 0; i < ta.failures.size(); ++i) {
    EXPECT_EQ(ta.failures[i].position, tb.failures[i].position);
    EXPECT_EQ(ta.failures[i].label, tb.failures[i].label);
  }
  EXPECT_EQ(ta.edges, tb.edges);
}

TEST_F(ExplorationTest, ReuseKeepsExactlyTheInWindowNodes) {
  auto first = makePlanner(6.0, Vec3(-2.0, 0.0, 0.75));
  first->solve(10.0);
  std::vector<Vec3> seeds;
  for (const TreeNode& n : first->getExplorationTree().nodes) seeds.push_back(n.position);
  // The robot moved 2 m along -y; the new window is 3 m wide on each side.
  const Vec3 root(-2.0, -2.0, 0.75);
  std::size_t inside = 0;
  for (const Vec3& p : seeds) {
    inside += std::abs(p.x() - root.x()) <= 3.0 && std::abs(p.y() - root.y()) <= 3.0 ? 1 : 0;
  }
  auto second = makePlanner(3.0, root);
  second->setSeedNodes(seeds);
  second->solve(ob::plannerAlwaysTerminatingCondition());
  const ExplorationTree& tree = second->getExplorationTree();
  EXPECT_EQ(tree.nodes.size(), 1 + inside);
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    // A re-used seed sits where the terrain-following motion ends: the seed, up to rounding.
    const Vec3& p = tree.nodes[i].position;
    EXPECT_TRUE(std::any_of(seeds.begin(), seeds.end(), [&p](const Vec3& s) {
      return (s - p).norm() < 1e-9;
    })) << p.transpose();
  }
  // clear() forgets the seeds and the graph.
  second->clear();
  EXPECT_TRUE(second->getExplorationTree().nodes.empty());
}

TEST_F(ExplorationTest, ASeedWhereANodeStandsIsNotInsertedAgain) {
  // The robot stopped on a node of the previous graph: that seed is the new root's position.
  const Vec3 root(-2.0, -2.0, 0.75);
  auto planner = makePlanner(3.0, root);
  planner->setSeedNodes({root, Vec3(-1.5, -2.0, 0.75), Vec3(-1.5, -2.0, 0.75)});
  planner->solve(ob::plannerAlwaysTerminatingCondition());
  const ExplorationTree& tree = planner->getExplorationTree();
  ASSERT_EQ(tree.nodes.size(), 2u);  // the root and one copy of the other seed
  EXPECT_TRUE(tree.nodes[1].position.isApprox(Vec3(-1.5, -2.0, 0.75), 1e-9));
}

TEST_F(ExplorationTest, TheStopReasonNamesTheRuleThatEndedTheGrowth) {
  auto planner = makePlanner(15.0, Vec3(0.0, 0.0, 0.75));
  EXPECT_EQ(planner->getStopReason(), ExplorationRRG::StopReason::kNone);
  planner->solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_EQ(planner->getStopReason(), ExplorationRRG::StopReason::kTerminated);
  planner->clear();
  EXPECT_EQ(planner->getStopReason(), ExplorationRRG::StopReason::kNone);
  // The small room fills up long before 10 s: the window holds no room for another node.
  planner->solve(10.0);
  EXPECT_EQ(planner->getStopReason(), ExplorationRRG::StopReason::kSaturated)
      << ExplorationRRG::toString(planner->getStopReason());
  EXPECT_STREQ(ExplorationRRG::toString(ExplorationRRG::StopReason::kAttemptGuard),
               "attempt_guard");
}

TEST_F(ExplorationTest, StartInCollisionIsInvalidStart) {
  auto planner = makePlanner(15.0, Vec3(2.9, 0.0, 0.75));
  EXPECT_EQ(planner->solve(0.5), ob::PlannerStatus::INVALID_START);
  // The exploration loop's next plan replaces the start in the same problem definition; the
  // planner, which has no graph, takes the new one (it used to count the start as used and fail
  // every later solve).
  pdef_->clearStartStates();
  ob::ScopedState<> s(si_->getStateSpace());
  s = std::vector<double>{0.0, 0.0, 0.75};
  pdef_->addStartState(s);
  EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(planner->getExplorationTree().nodes.empty());
  // The same invalid start again is refused again.
  pdef_->clearStartStates();
  planner->clear();
  s = std::vector<double>{2.9, 0.0, 0.75};
  pdef_->addStartState(s);
  EXPECT_EQ(planner->solve(0.5), ob::PlannerStatus::INVALID_START);
  EXPECT_EQ(planner->solve(0.5), ob::PlannerStatus::INVALID_START);
}

}  // namespace
}  // namespace gg::planners

namespace gg::planners {
namespace {

TEST(ClassifyingMotionValidatorTest, CountersAndLastValidAreOmplConformant) {
  map::OccupancyMap m{map::MapConfig()};
  test::makeObservedFloor(m, Vec2(-3.0, -3.0), Vec2(3.0, 3.0));
  test::fillBox(m, Vec3(1.5, -3.0, 0.0), Vec3(2.1, 3.0, 2.4), CellState::kOccupied);
  auto classifier = std::make_shared<map::StateClassifier>(m, map::RobotConfig());
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(-3.0, 3.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  installClassifier(si, classifier);
  si->setup();
  const auto& mv = si->getMotionValidator();
  ob::ScopedState<> a(space), b(space), c(space);
  a = std::vector<double>{-1.0, 0.0};
  b = std::vector<double>{0.5, 0.0};
  c = std::vector<double>{2.5, 0.0};
  EXPECT_TRUE(mv->checkMotion(a.get(), b.get()));
  EXPECT_FALSE(mv->checkMotion(a.get(), c.get()));
  std::pair<ob::State*, double> last(si->allocState(), -1.0);
  EXPECT_FALSE(mv->checkMotion(a.get(), c.get(), last));
  // The last valid sample keeps the body 0.3 m away from the wall face at x = 1.5.
  EXPECT_LE(last.first->as<ob::RealVectorStateSpace::StateType>()->values[0], 1.2 + 1e-9);
  EXPECT_GT(last.second, 0.0);
  EXPECT_LT(last.second, 1.0);
  si->freeState(last.first);
  EXPECT_EQ(mv->getValidMotionCount(), 1u);
  EXPECT_EQ(mv->getInvalidMotionCount(), 2u);
  // A stock planner sees an ordinary checker.
  ob::ScopedState<> inside_wall(space);
  inside_wall = std::vector<double>{1.8, 0.0};
  EXPECT_TRUE(si->isValid(a.get()));
  EXPECT_FALSE(si->isValid(inside_wall.get()));
}

}  // namespace
}  // namespace gg::planners

namespace gg::planners {
namespace {

// A 3.3 m x 3 m room on an observed floor whose only exit is a door of three free voxels in its
// east wall (x in [0.3, 0.6), y in [-0.6, 0.3)): the 0.6 m body passes only with its centre
// within 0.15 m of the door's axis. Most uniform samples fall outside the room and send the
// room's nodes into its walls (the office world's start room, seed 4); over ten seeds the bridge
// test's samples, in the doorway, let the graph leave the room more often.
TEST(BridgeSamplesTest, TheGraphCrossesANarrowDoorMoreOften) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  map::OccupancyMap map{map::MapConfig()};
  test::makeObservedFloor(map, Vec2(-9.0, -9.0), Vec2(9.0, 9.0));
  test::fillBox(map, Vec3(0.3, -1.8, 0.0), Vec3(0.6, -0.6, 2.4), CellState::kOccupied);
  test::fillBox(map, Vec3(0.3, 0.3, 0.0), Vec3(0.6, 1.8, 2.4), CellState::kOccupied);
  test::fillBox(map, Vec3(-3.3, -1.8, 0.0), Vec3(0.6, -1.5, 2.4), CellState::kOccupied);
  test::fillBox(map, Vec3(-3.3, 1.5, 0.0), Vec3(0.6, 1.8, 2.4), CellState::kOccupied);
  test::fillBox(map, Vec3(-3.3, -1.8, 0.0), Vec3(-3.0, 1.8, 2.4), CellState::kOccupied);
  auto classifier = std::make_shared<map::StateClassifier>(map, map::RobotConfig());
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  b.setLow(-20.0);
  b.setHigh(20.0);
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  installClassifier(si, classifier);
  si->setup();
  auto ranker = std::make_shared<XRanker>();
  const auto crossings = [&](double bridge_bias) {
    int crossed = 0;
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      auto planner = std::make_shared<ExplorationRRG>(si);
      planner->setWindowHalfX(8.0);
      planner->setWindowHalfY(8.0);
      planner->setMode(ExplorationRRG::Mode::kExploration);
      planner->setRanker(ranker);
      planner->setSeed(seed);
      planner->setBridgeBias(bridge_bias);
      planner->setMinNewNodesWithGain(200);  // grow the full node budget
      auto pdef = std::make_shared<ob::ProblemDefinition>(si);
      ob::ScopedState<> s(space);
      s = std::vector<double>{-1.5, 0.0, 0.75};
      pdef->addStartState(s);
      pdef->setGoal(std::make_shared<ExplorationGoal>(si));
      planner->setProblemDefinition(pdef);
      planner->setup();
      planner->solve(ob::timedPlannerTerminationCondition(10.0));
      const ExplorationTree& tree = planner->getExplorationTree();
      crossed += std::any_of(tree.nodes.begin(), tree.nodes.end(),
                             [](const TreeNode& n) { return n.position.x() > 1.0; });
    }
    return crossed;
  };
  const int uniform = crossings(0.0), bridge = crossings(0.2);
  EXPECT_GT(bridge, uniform);
  EXPECT_GE(bridge, 8);
  EXPECT_THROW(ExplorationRRG(si).setBridgeBias(1.5), ompl::Exception);
}

}  // namespace
}  // namespace gg::planners
