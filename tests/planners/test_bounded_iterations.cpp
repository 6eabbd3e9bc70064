// ExplorationRRG's bounded exploration iterations: one failure record per hull cell without
// changing the hull, the saturation stop, DSVP's early stop re-checked after every new node,
// at most one ranking after the termination condition, and one graph metric for the returned
// and the scored path.
#include <algorithm>
#include <functional>
#include <memory>
#include <random>

#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "gg/hull/hull_builder.h"
#include "gg/hull/hull_input.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"
#include "gg/planners/support/failure_cell_filter.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;

// Scores from a function of the tree, counting its calls and those made after `fired`.
class FunctionRanker : public ViewpointRanker {
 public:
  explicit FunctionRanker(std::function<double(const ExplorationTree&, std::size_t)> f)
      : f_(std::move(f)) {}
  std::vector<double> scoreNodes(const ExplorationTree& tree) override {
    ++calls;
    if (fired != nullptr && *fired) ++calls_after_termination;
    std::vector<double> s(tree.nodes.size(), 0.0);
    for (std::size_t i = 1; i < s.size(); ++i) s[i] = f_(tree, i);
    return s;
  }
  int calls = 0, calls_after_termination = 0;
  const bool* fired = nullptr;

 private:
  std::function<double(const ExplorationTree&, std::size_t)> f_;
};

// An observed floor with a wall across x = 3 m and unobserved space beyond `half`.
class BoundedTest : public ::testing::Test {
 protected:
  void build(double half) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    test::makeObservedFloor(map_, Vec2(-half, -half), Vec2(half, half));
    test::fillBox(map_, Vec3(3.0, -half, 0.0), Vec3(3.6, half, 2.4), CellState::kOccupied);
    classifier_ = std::make_shared<map::StateClassifier>(map_, map::RobotConfig());
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(-40.0, 40.0);
    si_ = std::make_shared<ob::SpaceInformation>(space);
    installClassifier(si_, classifier_);
    si_->setup();
  }

  std::shared_ptr<ExplorationRRG> makePlanner(ViewpointRankerPtr ranker, double window_half,
                                              std::uint32_t seed = 7) {
    auto planner = std::make_shared<ExplorationRRG>(si_);
    planner->setWindowHalfX(window_half);
    planner->setWindowHalfY(window_half);
    planner->setMode(ExplorationRRG::Mode::kExploration);
    planner->setRanker(std::move(ranker));
    planner->setSeed(seed);
    pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
    ob::ScopedState<> s(si_->getStateSpace());
    s = std::vector<double>{0.0, 0.0, 0.75};
    pdef_->addStartState(s);
    pdef_->setGoal(std::make_shared<ExplorationGoal>(si_));
    planner->setProblemDefinition(pdef_);
    planner->setup();
    return planner;
  }

  static unsigned long iterations(const ExplorationRRG& planner,
                                  const ob::SpaceInformationPtr& si) {
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    return std::stoul(data.properties["iterations INTEGER"]);
  }

  map::OccupancyMap map_{map::MapConfig()};
  std::shared_ptr<map::StateClassifier> classifier_;
  ob::SpaceInformationPtr si_;
  ob::ProblemDefinitionPtr pdef_;
};

std::shared_ptr<FunctionRanker> zeroRanker() {
  return std::make_shared<FunctionRanker>([](const ExplorationTree&, std::size_t) { return 0.0; });
}

TEST(FailureCellFilterTest, KeepsWhatTheHullsDownsamplingKeeps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  std::uniform_int_distribution<int> l(0, 3);
  std::vector<hull::HullPoint> all;
  for (int i = 0; i < 5000; ++i) {
    // Coarse coordinates so that equal positions and cell edges occur.
    all.push_back({Vec2(std::round(u(rng) * 8.0) / 8.0, std::round(u(rng) * 8.0) / 8.0),
                   static_cast<PointLabel>(l(rng))});
  }
  for (const hull::HullConfig config : {hull::HullConfig(), [] {
                                          hull::HullConfig c;
                                          c.downsample_cell = 0.3;
                                          c.label_precedence = {
                                              PointLabel::kUnknown, PointLabel::kSuccessful,
                                              PointLabel::kOccupied, PointLabel::kBeyondWindow};
                                          return c;
                                        }()}) {
    FailureCellFilter filter;
    filter.reset({config.downsample_cell, config.label_precedence});
    std::vector<hull::HullPoint> kept;
    for (const hull::HullPoint& p : all) {
      const FailureCellFilter::Decision d = filter.offer(p.position, p.label, kept.size());
      if (d.action == FailureCellFilter::Action::kAppend) kept.push_back(p);
      if (d.action == FailureCellFilter::Action::kReplace) kept[d.index] = p;
    }
    EXPECT_EQ(kept.size(), filter.size());
    const std::vector<hull::HullPoint> a = hull::downsample(all, config);
    const std::vector<hull::HullPoint> b = hull::downsample(kept, config);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), kept.size());  // one record per cell, exactly the cell's survivor
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].position, b[i].position);
      EXPECT_EQ(a[i].label, b[i].label);
    }
  }
}

TEST_F(BoundedTest, MergedRecordsGiveTheHullOfAllRecords) {
  build(6.0);
  auto merged = makePlanner(zeroRanker(), 15.0);
  merged->solve(10.0);
  auto all = makePlanner(zeroRanker(), 15.0);
  all->setMergeFailures(false);
  all->solve(10.0);
  const ExplorationTree& a = merged->getExplorationTree();
  const ExplorationTree& b = all->getExplorationTree();
  // The records do not steer the growth: same graph.
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_GT(b.failures.size(), 5 * a.failures.size());
  const hull::LabeledPolygon ha = hull::buildHull(a, hull::HullConfig());
  const hull::LabeledPolygon hb = hull::buildHull(b, hull::HullConfig());
  ASSERT_GE(ha.size(), 3u);
  EXPECT_EQ(ha.vertices, hb.vertices);
  EXPECT_EQ(ha.labels, hb.labels);
  EXPECT_EQ(merged->getFailedAttempts(), all->getFailedAttempts());
}

TEST_F(BoundedTest, SaturatedGraphStopsAfterSaturationAttemptsWithoutANewNode) {
  build(4.0);
  auto a = makePlanner(zeroRanker(), 15.0);
  a->setSaturationAttempts(3000);
  EXPECT_EQ(a->solve(30.0), ob::PlannerStatus::APPROXIMATE_SOLUTION);
  const std::size_t nodes = a->getExplorationTree().nodes.size();
  ASSERT_LT(nodes, 200u);  // saturated, not stopped by the node budget
  auto b = makePlanner(zeroRanker(), 15.0);
  b->setSaturationAttempts(3100);
  b->solve(30.0);
  // Same seed, same growth; 100 more attempts without a new node before the stop.
  ASSERT_EQ(b->getExplorationTree().nodes.size(), nodes);
  EXPECT_EQ(iterations(*b, si_), iterations(*a, si_) + 100);
  // DSVP's guard alone (kDsvpAttemptGuardFactor x (nodes + 1) attempts) runs far longer.
  EXPECT_GT(kDsvpAttemptGuardFactor * (nodes + 1), iterations(*a, si_) + 10000);
}

TEST_F(BoundedTest, EarlyStopIsRecheckedAfterEveryNewNode) {
  build(12.0);
  // A positive score appears only once the graph has 126 nodes: 6 new nodes after the 120th.
  auto ranker = std::make_shared<FunctionRanker>(
      [](const ExplorationTree& t, std::size_t) { return t.nodes.size() >= 126 ? 1.0 : 0.0; });
  auto planner = makePlanner(ranker, 15.0);
  EXPECT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner->getExplorationTree().nodes.size(), 126u);
  // Checks at 121, 122, ..., 126 nodes; the last one's scores are the final ranking.
  EXPECT_EQ(ranker->calls, 6);
}

TEST_F(BoundedTest, AtMostOneRankingAfterTheTerminationCondition) {
  build(12.0);
  for (const unsigned long stop_after : {50ul, 400ul, 3000ul}) {
    auto ranker = zeroRanker();
    auto planner = makePlanner(ranker, 15.0);
    planner->setMaxNewNodes(5000);  // only the termination condition stops it
    bool fired = false;
    unsigned long evaluations = 0;
    ranker->fired = &fired;
    const ob::PlannerTerminationCondition ptc([&] {
      fired = fired || ++evaluations > stop_after;
      return fired;
    });
    planner->solve(ptc);
    EXPECT_TRUE(fired) << stop_after;
    EXPECT_LE(ranker->calls_after_termination, 1) << stop_after;
    EXPECT_GE(ranker->calls, 1) << stop_after;
  }
}

TEST_F(BoundedTest, ReturnedPathIsTheScoredPath) {
  build(6.0);
  // Unobserved space beyond the observed floor gives Graph Gain at the border.
  gain::GainConfig config;
  config.method = gain::GainMethod::kGraph;
  auto ranker =
      std::make_shared<GainRanker>(std::make_shared<gain::ExplorationRanker>(map_, config));
  auto planner = makePlanner(ranker, 15.0);
  ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  const gain::RankingResult& r = ranker->lastResult();
  ASSERT_GE(r.best, 1);
  const auto* path = pdef_->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  const ExplorationTree& tree = planner->getExplorationTree();
  ASSERT_EQ(path->getStateCount(), r.best_path.size());
  double length = 0.0;
  for (std::size_t i = 0; i < r.best_path.size(); ++i) {
    const double* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_EQ(Vec3(v[0], v[1], v[2]), tree.nodes[r.best_path[i]].position);
    if (i > 0) {
      length +=
          (tree.nodes[r.best_path[i]].position - tree.nodes[r.best_path[i - 1]].position).norm();
    }
  }
  // One metric: the ranker's path length is the 3-D length of the returned path.
  EXPECT_NEAR(r.path_length[r.best], length, 1e-9);
  EXPECT_NEAR(tree.nodes[r.best].cost_from_root, length, 1e-9);
}

}  // namespace
}  // namespace gg::planners
