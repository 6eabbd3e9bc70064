// V_ch across planning iterations (the paper's §III pruning rule): the rule itself, the API's
// order with clear(), and a corridor whose east wall, seen at iteration k, still blocks Graph
// Gain at iteration k+1 after the window moved 5 m.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "gg/gain/gain_factory.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"
#include "gg/planners/support/vch_pruning.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;

TEST(VchPruningTest, PaperRule) {
  const VchWindow w{Vec2(1.0, 0.0), 4.0, 3.0, 2.0};  // x in [-3, 5], y in [-3, 3], range +2 m
  const std::vector<VchPoint> in = {
      {Vec3(0.0, 0.0, 0.75), PointLabel::kSuccessful},     // inside: kept
      {Vec3(5.0, 3.0, 0.75), PointLabel::kOccupied},       // on the window's corner: kept
      {Vec3(1.0, 1.0, 0.75), PointLabel::kUnknown},        // inside: dropped
      {Vec3(2.0, -2.0, 0.75), PointLabel::kBeyondWindow},  // inside now: dropped
      {Vec3(6.0, 0.0, 0.75), PointLabel::kOccupied},       // in the ring: beyond-window
      {Vec3(-4.5, 4.5, 0.75), PointLabel::kUnknown},       // in the ring: beyond-window
      {Vec3(7.5, 0.0, 0.75), PointLabel::kSuccessful},     // beyond the range: dropped
      {Vec3(0.0, -5.01, 0.75), PointLabel::kOccupied},     // beyond the range: dropped
      {Vec3(NAN, 0.0, 0.75), PointLabel::kOccupied},       // not a position: dropped
  };
  const std::vector<VchPoint> out = pruneCarriedVch(in, w);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].position, in[0].position);
  EXPECT_EQ(out[0].label, PointLabel::kSuccessful);
  EXPECT_EQ(out[1].label, PointLabel::kOccupied);
  EXPECT_EQ(out[2].position, in[4].position);
  EXPECT_EQ(out[2].label, PointLabel::kBeyondWindow);
  EXPECT_EQ(out[3].position, in[5].position);
  EXPECT_EQ(out[3].label, PointLabel::kBeyondWindow);
}

// A closed corridor x in [-9, 9], y in [-1.5, 1.5] (inner faces), fully observed; the robot
// plans with a 12 m window and Graph Gain.
class CorridorTest : public ::testing::Test {
 protected:
  CorridorTest() {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    test::makeObservedFloor(map_, Vec2(-9.3, -1.8), Vec2(9.3, 1.8));
    const auto wall = [&](const Vec3& lo, const Vec3& hi) {
      test::fillBox(map_, lo, hi, CellState::kOccupied);
    };
    wall(Vec3(-9.3, -1.8, 0.0), Vec3(9.3, -1.5, 2.4));
    wall(Vec3(-9.3, 1.5, 0.0), Vec3(9.3, 1.8, 2.4));
    wall(Vec3(-9.3, -1.8, 0.0), Vec3(-9.0, 1.8, 2.4));
    wall(Vec3(9.0, -1.8, 0.0), Vec3(9.3, 1.8, 2.4));  // the east wall
    classifier_ = std::make_shared<map::StateClassifier>(map_, map::RobotConfig());
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-30.0, 30.0);
    si_ = std::make_shared<ob::SpaceInformation>(space);
    installClassifier(si_, classifier_);
    si_->setup();
    config_.method = gain::GainMethod::kGraph;
    config_.window_half_extent_m = Vec3(kHalf, kHalf, 5.0);
    ranker_ =
        std::make_shared<GainRanker>(std::make_shared<gain::ExplorationRanker>(map_, config_));
    planner_ = std::make_shared<ExplorationRRG>(si_);
    planner_->setWindowHalfX(kHalf);
    planner_->setWindowHalfY(kHalf);
    planner_->setMode(ExplorationRRG::Mode::kExploration);
    planner_->setRanker(ranker_);
    planner_->setSeed(11);
    pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
    pdef_->setGoal(std::make_shared<ExplorationGoal>(si_));
    planner_->setProblemDefinition(pdef_);
    planner_->setup();
  }

  void setStart(double x) {
    pdef_->clearStartStates();
    pdef_->clearSolutionPaths();
    ob::ScopedState<> s(si_->getStateSpace());
    s = std::vector<double>{x, 0.0, 0.75};
    pdef_->addStartState(s);
  }

  // Graph Gain credited behind the east wall (cells with x >= 9 m), summed over the nodes of
  // the last solve, with the hull the ranker built.
  double gainBehindEastWall() const {
    gain::GainContext context;
    context.hull = &ranker_->ranker().lastHull();
    context.window = Aabb{Vec3(9.0, -10.0, -10.0), Vec3(20.0, 10.0, 10.0)};
    const auto evaluator = gain::makeGainEvaluator(map_, config_);
    evaluator->prepare(context);
    double sum = 0.0;
    for (const TreeNode& n : planner_->getExplorationTree().nodes) {
      sum += evaluator->evaluate(n.position).volume_m3;
    }
    return sum;
  }

  // Labels of the hull vertices at the east end (x > 7.5 m).
  std::vector<PointLabel> eastHullLabels() const {
    const hull::LabeledPolygon& hull = ranker_->ranker().lastHull();
    std::vector<PointLabel> labels;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      if (hull.vertices[i].x() > 7.5) labels.push_back(hull.labels[i]);
    }
    return labels;
  }

  // Iteration k at x = 4 (the window x in [-8, 16] holds the east wall), then k+1 at x = -1:
  // the window moved 5 m west, the east wall is still well inside it, and the new graph may grow
  // by only 5 nodes.
  void twoIterations(bool carry_vch) {
    setStart(4.0);
    ASSERT_NE(planner_->solve(20.0), ob::PlannerStatus::INVALID_START);
    k_east_labels_ = eastHullLabels();
    k_vch_ = planner_->getVch();
    std::vector<Vec3> seeds;
    for (const TreeNode& n : planner_->getExplorationTree().nodes) seeds.push_back(n.position);
    planner_->clear();
    planner_->setSeedNodes(seeds);
    if (carry_vch) planner_->setCarriedVch(k_vch_);
    planner_->setMaxNewNodes(5);
    planner_->setMinNewNodesWithGain(5);
    setStart(-1.0);
    ASSERT_NE(planner_->solve(20.0), ob::PlannerStatus::INVALID_START);
  }

  static constexpr double kHalf = 12.0;
  map::OccupancyMap map_{map::MapConfig()};
  std::shared_ptr<map::StateClassifier> classifier_;
  ob::SpaceInformationPtr si_;
  ob::ProblemDefinitionPtr pdef_;
  gain::GainConfig config_;
  std::shared_ptr<GainRanker> ranker_;
  std::shared_ptr<ExplorationRRG> planner_;
  std::vector<PointLabel> k_east_labels_;
  std::vector<VchPoint> k_vch_;
};

TEST_F(CorridorTest, WallSeenAtIterationKStillBlocksGainAtKPlus1) {
  twoIterations(true);
  // Iteration k saw the east wall: its hull vertices there are occupied.
  ASSERT_GE(k_east_labels_.size(), 2u);
  for (PointLabel l : k_east_labels_) EXPECT_EQ(l, PointLabel::kOccupied);
  // k+1: still occupied, and nothing behind the wall is credited.
  const std::vector<PointLabel> east = eastHullLabels();
  ASSERT_GE(east.size(), 2u);
  for (PointLabel l : east) EXPECT_EQ(l, PointLabel::kOccupied);
  EXPECT_EQ(gainBehindEastWall(), 0.0);
  // The carried points are in the records (parent -1), pruned by the rule: the beyond-window
  // points of k at the old west edge (x < -8) are inside the new window and dropped; nothing is
  // unknown in a closed corridor.
  const ExplorationTree& tree = planner_->getExplorationTree();
  const auto carried = std::count_if(tree.failures.begin(), tree.failures.end(),
                                     [](const ExpansionFailure& f) { return f.parent < 0; });
  EXPECT_GT(carried, 10);
  for (const ExpansionFailure& f : tree.failures) {
    if (f.parent < 0) {
      EXPECT_NE(f.label, PointLabel::kUnknown);
      EXPECT_NE(f.label, PointLabel::kBeyondWindow);  // all inside x in [-13, 11]
    }
  }
  ob::PlannerData data(si_);
  planner_->getPlannerData(data);
  EXPECT_EQ(data.properties["carried vch points INTEGER"], std::to_string(carried));
  std::printf(
      "V_ch carried: k east hull vertices %zu (all occupied), k+1 east hull vertices %zu "
      "(all occupied), %ld carried records, %zu nodes, gain behind the wall %.3f m^3\n",
      k_east_labels_.size(), east.size(), static_cast<long>(carried), tree.nodes.size(),
      gainBehindEastWall());
}

TEST_F(CorridorTest, WithoutCarriedVchGainAppearsBehindTheWall) {
  // The failure the paper's pruning prevents: with only the seed nodes re-used, the walls' earlier
  // occupied records are gone, the hull is bounded by successful nodes in places, and Graph Gain
  // is credited behind the wall (through those passable hull edges).
  twoIterations(false);
  const std::vector<PointLabel> east = eastHullLabels();
  const auto passable = std::count_if(east.begin(), east.end(), [](PointLabel l) {
    return l == PointLabel::kSuccessful || l == PointLabel::kUnknown;
  });
  std::printf(
      "V_ch not carried: k+1 east hull vertices %zu (%ld passable), gain behind the wall "
      "%.3f m^3\n",
      east.size(), static_cast<long>(passable), gainBehindEastWall());
  EXPECT_GT(gainBehindEastWall(), 0.0);
}

TEST_F(CorridorTest, ClearDropsCarriedVchAndSeedsCarryOverKeepsThem) {
  setStart(4.0);
  planner_->solve(20.0);
  const std::size_t nodes = planner_->getExplorationTree().nodes.size();
  const std::vector<VchPoint> vch = planner_->getVch();
  EXPECT_EQ(vch.size(), nodes + planner_->getExplorationTree().failures.size());
  // clear() after setCarriedVch/setSeedNodes forgets both.
  planner_->setCarriedVch(vch);
  planner_->clear();
  planner_->solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_EQ(planner_->getExplorationTree().nodes.size(), 1u);
  EXPECT_TRUE(planner_->getExplorationTree().failures.empty());
  // carryOver() keeps them for the next solve.
  planner_->clear();
  planner_->solve(20.0);
  planner_->carryOver();
  EXPECT_TRUE(planner_->getExplorationTree().nodes.empty());
  planner_->solve(ob::plannerAlwaysTerminatingCondition());
  const ExplorationTree& tree = planner_->getExplorationTree();
  EXPECT_GT(tree.nodes.size(), nodes / 2);  // the seeds reconnected
  EXPECT_TRUE(std::all_of(tree.failures.begin(), tree.failures.end(),
                          [](const ExpansionFailure& f) { return f.parent < 0; }));
  EXPECT_FALSE(tree.failures.empty());
}

}  // namespace
}  // namespace gg::planners
