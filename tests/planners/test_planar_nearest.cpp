// The planner's 2-d tree against the linear scan it replaced (the oracle): same index for every
// query, ties to the lowest index included.
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gg/planners/planar_nearest.h"

namespace gg::planners {
namespace {

std::size_t scanNearest(const std::vector<Vec2>& points, const Vec2& q) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d2 = (points[i] - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

// Checks every query after every insertion.
void expectSameAsScan(const std::vector<Vec2>& points, const std::vector<Vec2>& queries) {
  PlanarNearest tree;
  std::vector<Vec2> inserted;
  for (const Vec2& p : points) {
    tree.add(p);
    inserted.push_back(p);
    for (const Vec2& q : queries) {
      ASSERT_EQ(tree.nearest(q), scanNearest(inserted, q))
          << "after " << inserted.size() << " points, query (" << q.x() << ", " << q.y() << ")";
    }
  }
}

TEST(PlanarNearestTest, RandomPointsMatchTheScan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-15.0, 15.0);
  std::vector<Vec2> points, queries;
  for (int i = 0; i < 400; ++i) points.emplace_back(u(rng), u(rng));
  // Queries inside and far outside the points' box, as the planner's disc samples are.
  for (int i = 0; i < 60; ++i) queries.emplace_back(1.5 * u(rng), 1.5 * u(rng));
  expectSameAsScan(points, queries);
}

TEST(PlanarNearestTest, TiesAndDuplicatesGoToTheLowestIndex) {
  // Points on a 1 m lattice, each twice, queried at lattice points, cell centres and edge
  // midpoints, where two or four points are equally near.
  std::vector<Vec2> points, queries;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> k(-4, 4);
  for (int i = 0; i < 120; ++i) {
    const Vec2 p(k(rng), k(rng));
    points.push_back(p);
    points.push_back(p);
  }
  for (int x = -5; x <= 5; ++x) {
    for (int y = -5; y <= 5; ++y) {
      queries.emplace_back(x, y);
      queries.emplace_back(x + 0.5, y + 0.5);
      queries.emplace_back(x + 0.5, y);
    }
  }
  expectSameAsScan(points, queries);
}

TEST(PlanarNearestTest, SortedInsertionOrderStillExact) {
  // A degenerate order (a line, sorted): the tree is a list, queries stay exact.
  std::vector<Vec2> points, queries;
  for (int i = 0; i < 200; ++i) points.emplace_back(0.1 * i, 2.0);
  for (int i = -5; i < 30; ++i) queries.emplace_back(0.73 * i, (i % 3) - 1.0);
  expectSameAsScan(points, queries);
}

TEST(PlanarNearestTest, ClearForgetsThePoints) {
  PlanarNearest tree;
  tree.add(Vec2(5.0, 5.0));
  tree.clear();
  EXPECT_EQ(tree.size(), 0u);
  tree.add(Vec2(-1.0, 0.0));
  tree.add(Vec2(1.0, 0.0));
  EXPECT_EQ(tree.nearest(Vec2(4.0, 4.0)), 1u);
  EXPECT_EQ(tree.nearest(Vec2(0.0, 3.0)), 0u);
}

}  // namespace
}  // namespace gg::planners
