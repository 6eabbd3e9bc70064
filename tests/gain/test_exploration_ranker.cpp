// DTW, its guard, and DSVP's exploration gain on tiny trees with known volumetric gains.
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "support/map_builders.h"
#include <gtest/gtest.h>

#include "gg/gain/dtw.h"
#include "gg/gain/exploration_ranker.h"

namespace gg::gain {
namespace {

TEST(DtwTest, KnownValues) {
  const std::vector<Vec2> a = {{0, 0}, {1, 0}, {2, 0}, {4, 0}};
  const std::vector<Vec2> b = {{1, 0}, {2, 0}, {3, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(dtwDistance(a, a), 0.0);
  EXPECT_DOUBLE_EQ(dtwDistance(a, b), 2.0);  // worked out by hand
  EXPECT_DOUBLE_EQ(dtwDistance(b, a), 2.0);
  EXPECT_DOUBLE_EQ(dtwDistance({{0, 0}}, {{3, 4}}), 5.0);
  EXPECT_TRUE(std::isinf(dtwDistance({}, b)));
}

TEST(DtwTest, GuardKeepsTheDivisorPositiveAndMonotone) {
  // DSVP's ln(0.2 * DTW) is negative below DTW = 5 and zero at 5; the guard floors it at 1.
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(2.0, 0.2, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(5.0, 0.2, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(0.0, 0.2, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(NAN, 0.2, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(-3.0, 0.2, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(100.0, 0.2, 1.0), std::log(20.0));
  EXPECT_DOUBLE_EQ(branchSimilarityDivisor(5.0, 0.2, 0.1), 0.1);
  double last = 0.0;
  for (double d = 0.0; d < 200.0; d += 0.5) {
    const double x = branchSimilarityDivisor(d, 0.2, 1.0);
    EXPECT_GE(x, last);
    EXPECT_GE(x, 1.0);
    last = x;
  }
}

// Returns fixed gains by node position.
class FixedGain : public GainEvaluator {
 public:
  explicit FixedGain(std::map<std::pair<double, double>, double> g) : gains_(std::move(g)) {}
  const char* name() const override { return "fixed"; }
  void prepare(const GainContext& c) override { hull_seen_ = c.hull != nullptr; }
  GainValue evaluate(const Vec3& v) override {
    const auto it = gains_.find({v.x(), v.y()});
    GainValue g;
    g.volume_m3 = it == gains_.end() ? 0.0 : it->second;
    return g;
  }
  bool hull_seen_ = false;

 private:
  std::map<std::pair<double, double>, double> gains_;
};

// root (0,0) - n1 (1,0) - n2 (2,0) - n3 (4,0);  root - n4 (0,4) - n5 (0,5);  n6 unconnected.
ExplorationTree tinyTree() {
  ExplorationTree t;
  const auto node = [&t](double x, double y, int parent) {
    t.nodes.push_back({Vec3(x, y, 0.75), parent, 0.0});
  };
  node(0, 0, -1);
  node(1, 0, 0);
  node(2, 0, 1);
  node(4, 0, 2);
  node(0, 4, 0);
  node(0, 5, 4);
  node(9, 9, -1);
  return t;
}

std::unique_ptr<FixedGain> gains() {
  return std::make_unique<FixedGain>(std::map<std::pair<double, double>, double>{
      {{1, 0}, 5.0}, {{4, 0}, 10.0}, {{0, 5}, 20.0}, {{9, 9}, 50.0}});
}

GainConfig rankingConfig() {
  GainConfig c;
  c.method = GainMethod::kUnknown;  // no hull needed by the fixed gains
  c.ranking.direction_coeff = 1.0;
  return c;
}

TEST(ExplorationRankerTest, DsvpTransformsAndPathScores) {
  ExplorationRanker ranker(gains(), rankingConfig());
  const RankingResult r = ranker.rank(tinyTree());
  ASSERT_EQ(r.score.size(), 7u);
  // n1 lies within the minimum gain range (3 m) of the robot: 0.
  EXPECT_EQ(r.exploration_gain[1], 0.0);
  // n3: path length 4, N = 1 + |{n1, n2, n3}| = 4 (the root is exactly 4 m away, not < 4).
  const double g3 = 10.0 * 0.3 / 4.0 * std::exp(0.1 * 4);
  // n5: path length 5, N = 1 + |{n4, n5}| = 3.
  const double g5 = 20.0 * 0.3 / 5.0 * std::exp(0.1 * 3);
  EXPECT_DOUBLE_EQ(r.exploration_gain[3], g3);
  EXPECT_DOUBLE_EQ(r.exploration_gain[5], g5);
  EXPECT_DOUBLE_EQ(r.score[3], g3);  // n1 and n2 contribute 0
  EXPECT_DOUBLE_EQ(r.score[5], g5);
  EXPECT_DOUBLE_EQ(r.path_length[3], 4.0);
  // The unconnected node has no path, so no score despite its gain.
  EXPECT_TRUE(std::isinf(r.path_length[6]));
  EXPECT_EQ(r.score[6], 0.0);
  EXPECT_EQ(r.best, 5);
  EXPECT_DOUBLE_EQ(r.best_score, g5);
  EXPECT_EQ(r.best_path, (std::vector<int>{0, 4, 5}));
  EXPECT_DOUBLE_EQ(r.volumetric_gain[6], 50.0);
}

TEST(ExplorationRankerTest, PreviousDirectionFavoursSimilarBranches) {
  ExplorationRanker ranker(gains(), rankingConfig());
  ranker.setPreviousPath({Vec3(0, 0, 0), Vec3(3, 0, 0)});  // explored towards +x last time
  ASSERT_TRUE(ranker.explorationDirection().has_value());
  const RankingResult r = ranker.rank(tinyTree());
  // DTW of n3's path against (1,0) .. (4,0) is 2: ln(1 * 2) < 1, floored: no division.
  EXPECT_DOUBLE_EQ(r.exploration_gain[3], 10.0 * 0.3 / 4.0 * std::exp(0.4));
  // n5's path turns away: divided by ln(DTW).
  const double step = 5.0 / 3.0;
  const double dtw =
      dtwDistance({{0, 0}, {0, 4}, {0, 5}}, {{step, 0}, {2 * step, 0}, {3 * step, 0}});
  EXPECT_NEAR(r.exploration_gain[5], 20.0 * 0.3 / 5.0 * std::exp(0.3) / std::log(dtw), 1e-12);
  EXPECT_EQ(r.best, 3);
  ranker.clearExplorationDirection();
  EXPECT_EQ(ranker.rank(tinyTree()).best, 5);
  ranker.setPreviousPath({Vec3(1, 1, 0), Vec3(1, 1, 5)});  // no x/y extent: no direction
  EXPECT_FALSE(ranker.explorationDirection().has_value());
}

TEST(ExplorationRankerTest, GraphEdgesGiveShorterPaths) {
  ExplorationTree t = tinyTree();
  t.nodes[2].position = Vec3(2, 1, 0.75);  // the tree path to n3: 1 + sqrt(2) + sqrt(5)
  ExplorationRanker ranker(gains(), rankingConfig());
  EXPECT_DOUBLE_EQ(ranker.rank(t).path_length[3], 1.0 + std::sqrt(2.0) + std::sqrt(5.0));
  t.edges.emplace_back(0, 3);   // a graph edge root - n3 of 4 m
  t.edges.emplace_back(2, 42);  // malformed edges are ignored
  const RankingResult r = ranker.rank(t);
  EXPECT_DOUBLE_EQ(r.path_length[3], 4.0);
  EXPECT_DOUBLE_EQ(r.score[3], r.exploration_gain[3]);
}

TEST(ExplorationRankerTest, TheTreesOwnShortestPathsAreScored) {
  // The planner hands over its shortest paths: n5 reached via n3 (a path Dijkstra would not
  // take), with the planner's lengths. The ranker scores exactly that path.
  ExplorationTree t = tinyTree();
  t.edges.emplace_back(3, 5);
  t.path_predecessor = {-1, 0, 1, 2, 0, 3, -1};
  const std::vector<double> cost = {
      0.0, 1.0, 2.0, 4.0, 4.0, 4.0 + std::sqrt(41.0), std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < cost.size(); ++i) t.nodes[i].cost_from_root = cost[i];
  ExplorationRanker ranker(gains(), rankingConfig());
  const RankingResult r = ranker.rank(t);
  EXPECT_DOUBLE_EQ(r.path_length[5], 4.0 + std::sqrt(41.0));
  EXPECT_DOUBLE_EQ(r.score[5], r.exploration_gain[3] + r.exploration_gain[5]);
  ASSERT_EQ(r.best, 5);
  EXPECT_EQ(r.best_path, (std::vector<int>{0, 1, 2, 3, 5}));
  // A cycle or a wrong size is not a set of paths: the ranker's own Dijkstra is used.
  t.path_predecessor = {-1, 0, 3, 2, 0, 3, -1};
  EXPECT_EQ(ranker.rank(t).best_path, (std::vector<int>{0, 4, 5}));
  t.path_predecessor = {-1, 0};
  EXPECT_EQ(ranker.rank(t).best_path, (std::vector<int>{0, 4, 5}));
}

TEST(ExplorationRankerTest, NoPositiveScoreMeansNoBest) {
  auto zero = std::make_unique<FixedGain>(std::map<std::pair<double, double>, double>{});
  ExplorationRanker ranker(std::move(zero), rankingConfig());
  const RankingResult r = ranker.rank(tinyTree());
  EXPECT_EQ(r.best, -1);
  EXPECT_TRUE(r.best_path.empty());
  EXPECT_TRUE(ranker.rank(ExplorationTree()).score.empty());
}

TEST(ExplorationRankerTest, GraphMethodBuildsTheHullAndTimesThePhases) {
  auto fixed = gains();
  FixedGain* raw = fixed.get();
  GainConfig c = rankingConfig();
  c.method = GainMethod::kGraph;
  ExplorationRanker ranker(std::move(fixed), c);
  const RankingResult r = ranker.rank(tinyTree());
  EXPECT_TRUE(raw->hull_seen_);
  EXPECT_GE(r.hull_vertices, 3u);
  EXPECT_EQ(ranker.lastHull().size(), r.hull_vertices);
  EXPECT_GE(r.timings.total_ms, r.timings.gain_ms);
  EXPECT_GE(r.timings.gain_ms, 0.0);
}

TEST(ExplorationRankerTest, RealGainsOnAnEmptyMap) {
  // With the map entirely unknown, Unknown Gain sees everything; Graph Gain sees everything
  // outside the tree's hull whose labels are all successful here.
  map::OccupancyMap m{map::MapConfig()};
  for (const GainMethod method : {GainMethod::kGraph, GainMethod::kUnknown}) {
    GainConfig c;
    c.method = method;
    ExplorationRanker ranker(m, c);
    const RankingResult r = ranker.rank(tinyTree());
    EXPECT_GE(r.best, 0) << toString(method);
    EXPECT_GT(r.volumetric_gain[3], 0.0) << toString(method);
  }
}

// Unknown Gain's gains are remembered by node position between the rankings of one solve; a
// ranking after the map or the robot changed gives what a fresh ranker gives.
TEST(ExplorationRankerTest, RememberedUnknownGainsAreTheFreshOnes) {
  map::OccupancyMap m{map::MapConfig()};
  GainConfig c;
  c.method = GainMethod::kUnknown;
  ExplorationRanker ranker(m, c);
  const ExplorationTree tree = tinyTree();
  const RankingResult first = ranker.rank(tree);
  EXPECT_EQ(ranker.rank(tree).volumetric_gain, first.volumetric_gain);
  // The map changes around node 3: the remembered gains must not survive it.
  std::vector<Vec3> wall;
  for (double y = -3.0; y <= 3.0; y += 0.3) {
    for (double z = 0.0; z <= 2.0; z += 0.3)
      wall.emplace_back(tree.nodes[3].position.x() + 0.6, y, z);
  }
  m.setCells(wall, CellState::kOccupied);
  const RankingResult after = ranker.rank(tree);
  ExplorationRanker fresh(m, c);
  EXPECT_EQ(after.volumetric_gain, fresh.rank(tree).volumetric_gain);
  EXPECT_NE(after.volumetric_gain, first.volumetric_gain);
  // Another root (the robot moved): the window moves with it.
  ExplorationTree moved = tree;
  moved.root = 1;
  EXPECT_EQ(ranker.rank(moved).volumetric_gain,
            ExplorationRanker(m, c).rank(moved).volumetric_gain);
}

TEST(ExplorationRankerTest, WallsTheMapKnowsJoinTheHullAndBlockTheView) {
  // A row of nodes along y = 0 up to x = 2.4, and a wall the map knows at x = 3.0 ... 3.3 (the
  // sensor-height layer), which no extension hit. Without the walls the hull's east side is
  // made of successful nodes and the view passes; with them, the wall columns within 1 m of a
  // node join V_ch as occupied points and the east side is the wall.
  map::OccupancyMap m{map::MapConfig()};
  test::fillBox(m, Vec3(3.0, -3.0, 0.6), Vec3(3.3, 3.0, 0.9), CellState::kOccupied);
  ExplorationTree t;
  for (int i = 0; i <= 4; ++i) {
    t.nodes.push_back({Vec3(0.6 * i, 0.0, 0.75), i - 1, 0.0});
    t.nodes.push_back({Vec3(0.6 * i, 0.9, 0.75), 2 * i, 0.0});
    t.nodes.push_back({Vec3(0.6 * i, -0.9, 0.75), 2 * i, 0.0});
  }
  // Re-link the parents: node k's parent is the node before it on the row along y = 0.
  for (std::size_t k = 0; k < t.nodes.size(); ++k) {
    t.nodes[k].parent = k == 0 ? -1 : static_cast<int>(k % 3 == 0 ? k - 3 : k - k % 3);
  }
  const std::size_t east = 12;  // the node at (2.4, 0)
  ASSERT_EQ(t.nodes[east].position.x(), 2.4);
  GainConfig c;
  c.method = GainMethod::kGraph;
  c.min_effective_gain = 0.0;
  ExplorationRanker plain(m, c);
  const RankingResult without = plain.rank(t);
  int occupied = 0;
  for (const PointLabel l : plain.lastHull().labels) occupied += l == PointLabel::kOccupied;
  EXPECT_EQ(occupied, 0);
  c.hull_wall_radius_m = 1.0;
  ExplorationRanker walled(m, c);
  const RankingResult with = walled.rank(t);
  occupied = 0;
  for (std::size_t i = 0; i < walled.lastHull().size(); ++i) {
    if (walled.lastHull().labels[i] != PointLabel::kOccupied) continue;
    ++occupied;
    EXPECT_NEAR(walled.lastHull().vertices[i].x(), 3.15, 0.3);
  }
  EXPECT_GE(occupied, 2);
  EXPECT_GT(without.volumetric_gain[east], 0.0);
  EXPECT_LT(with.volumetric_gain[east], without.volumetric_gain[east]);
  // A wall only ever takes view away (every node, including the west ones whose 5 m reach
  // also passes the wall).
  for (std::size_t k = 0; k < t.nodes.size(); ++k) {
    EXPECT_LE(with.volumetric_gain[k], without.volumetric_gain[k]) << "node " << k;
  }
}

}  // namespace
}  // namespace gg::gain
