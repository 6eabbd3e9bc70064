// Graph Gain on real hulls (hull::buildHull): the paper's Fig. 3. A tree wrapped by obstacle
// failures has no gain; a gap wider than the robot, where extensions entered unknown space,
// gives gain; a gap narrower than the robot is removed by the hull's narrow-gap filter.
#include <vector>

#include <gtest/gtest.h>

#include "gg/gain/graph_gain.h"
#include "gg/hull/hull_builder.h"

namespace gg::gain {
namespace {

// A 6 x 6 m room: nodes on a 0.8 m grid inside, failure records every 0.4 m along the walls,
// labelled unknown where `gap(y)` holds on the east wall.
template <class Gap>
ExplorationTree room(Gap gap) {
  ExplorationTree tree;
  for (double x = 1.0; x <= 5.01; x += 0.8) {
    for (double y = 1.0; y <= 5.01; y += 0.8) {
      tree.nodes.push_back({Vec3(x, y, 0.75), tree.nodes.empty() ? -1 : 0, 0.0});
    }
  }
  for (int i = 0; i <= 15; ++i) {
    const double s = 0.4 * i;
    const auto add = [&](double x, double y, PointLabel l) {
      tree.failures.push_back({Vec3(x, y, 0.75), l, 0, 0.5});
    };
    add(s, 0.0, PointLabel::kOccupied);
    add(s, 6.0, PointLabel::kOccupied);
    add(0.0, s, PointLabel::kOccupied);
    add(6.0, s, gap(s) ? PointLabel::kUnknown : PointLabel::kOccupied);
  }
  return tree;
}

std::vector<double> gains(const ExplorationTree& tree, CrossingRule rule) {
  const hull::LabeledPolygon p = hull::buildHull(tree, hull::HullConfig());
  GainConfig c;
  c.crossing_rule = rule;
  GraphGain g(c, 0.3);
  GainContext ctx;
  ctx.hull = &p;
  g.prepare(ctx);
  std::vector<double> out;
  for (const TreeNode& n : tree.nodes) out.push_back(g.evaluate(n.position).volume_m3);
  return out;
}

double total(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

TEST(GraphGainHullTest, FullyWrappedTreeHasNoGain) {
  const ExplorationTree tree = room([](double) { return false; });
  for (const CrossingRule rule :
       {CrossingRule::kNearest, CrossingRule::kFirstInOrder, CrossingRule::kAny}) {
    EXPECT_EQ(total(gains(tree, rule)), 0.0) << toString(rule);
  }
}

TEST(GraphGainHullTest, GapWiderThanTheRobotGivesGain) {
  // Unknown failures at y = 2.4 .. 3.6 on the east wall: a 2 m opening between obstacles.
  const ExplorationTree tree = room([](double y) { return y > 2.2 && y < 3.8; });
  const std::vector<double> g = gains(tree, CrossingRule::kNearest);
  EXPECT_GT(total(g), 0.0);
  // The node facing the gap sees through it; the node in the far corner (1, 1) does not.
  EXPECT_GT(g[tree.nodes.size() - 4], 0.0);  // (5, 3.4)
  EXPECT_EQ(g[0], 0.0);
}

TEST(GraphGainHullTest, GapNarrowerThanTheRobotIsBlocked) {
  // A single unknown failure at y = 3.2: the opening between its occupied neighbours is 0.8 m,
  // below 2 x robot size, so the narrow-gap filter blocks it.
  const ExplorationTree tree = room([](double y) { return y > 3.1 && y < 3.3; });
  const hull::LabeledPolygon p = hull::buildHull(tree, hull::HullConfig());
  bool has_unknown = false;
  for (std::size_t i = 0; i < p.size(); ++i) has_unknown |= p.labels[i] == PointLabel::kUnknown;
  EXPECT_TRUE(has_unknown);
  EXPECT_EQ(total(gains(tree, CrossingRule::kNearest)), 0.0);
}

}  // namespace
}  // namespace gg::gain
