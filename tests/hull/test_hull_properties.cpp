#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "support/hull_checks.h"
#include "support/rrt_point_sets.h"
#include <gtest/gtest.h>

#include "gg/hull/hull_builder.h"

namespace gg::hull {
namespace {

// 1,000 RRT-like point sets in random rooms-and-corridors worlds with random parameters: every
// documented invariant (hull_checks.h) holds and the result does not depend on input order.
TEST(HullPropertyTest, InvariantsHoldOnRandomRrtPointSets) {
  std::mt19937 rng(1234567);
  const std::array<double, 5> lengths = {0.3, 0.6, 1.2, 2.0, 3.5};
  const std::array<double, 4> cells = {0.0, 0.25, 0.5, 1.0};
  const std::array<double, 4> gaps = {0.0, 1.2, 2.5, 6.0};
  const std::array<double, 3> quanta = {0.0, 0.05, 0.25};
  std::uniform_int_distribution<int> rooms(1, 3);
  std::uniform_int_distribution<std::size_t> size(3, 600);
  int nontrivial = 0;
  std::size_t blocked = 0;
  std::size_t passable = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const test::RoomWorld w = test::makeRoomWorld(rng, rooms(rng), rooms(rng));
    const double quantum = quanta[static_cast<std::size_t>(trial) % quanta.size()];
    const ExplorationTree tree = test::growRrt(w, size(rng), rng, 1.0, quantum);
    HullConfig c;
    c.max_edge_length = lengths[rng() % lengths.size()];
    c.downsample_cell = cells[rng() % cells.size()];
    c.narrow_gap_length = gaps[rng() % gaps.size()];
    c.narrow_gap_measure = trial % 2 == 0 ? NarrowGapMeasure::kOpening : NarrowGapMeasure::kChain;
    std::shuffle(c.label_precedence.begin(), c.label_precedence.end(), rng);

    std::vector<HullPoint> points = collectHullPoints(tree);
    // Every tenth set is moved close to the accepted coordinate limit.
    if (trial % 10 == 0) {
      for (HullPoint& hp : points) hp.position += Vec2(999000.0, -999000.0);
    }
    const LabeledPolygon p = buildHull(points, c);
    ASSERT_EQ(test::hullProblem(points, c, p), "") << "trial " << trial;
    if (p.size() >= 3) ++nontrivial;
    for (std::size_t i = 0; i < p.size(); ++i) {
      blocked += p.blocked[i];
      passable += p.passable(i) ? 1 : 0;
    }

    std::shuffle(points.begin(), points.end(), rng);
    const LabeledPolygon q = buildHull(points, c);
    ASSERT_EQ(q.vertices, p.vertices) << "trial " << trial;
    ASSERT_EQ(q.labels, p.labels) << "trial " << trial;
    ASSERT_EQ(q.blocked, p.blocked) << "trial " << trial;
  }
  // The cases are not vacuous: real hulls, with both blocked and passable vertices.
  EXPECT_GT(nontrivial, 950);
  EXPECT_GT(blocked, 1000u);
  EXPECT_GT(passable, 1000u);
}

}  // namespace
}  // namespace gg::hull
