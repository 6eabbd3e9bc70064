// The planner's spacing grid against the brute-force test it replaced (the oracle).
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gg/planners/node_grid.h"

namespace gg::planners {
namespace {

bool bruteWithin(const std::vector<Vec2>& points, const Vec2& q, double radius) {
  for (const Vec2& p : points) {
    if ((p - q).norm() < radius) return true;
  }
  return false;
}

TEST(NodeGridTest, AgreesWithBruteForceInsideAndOutsideTheWindow) {
  NodeGrid grid;
  const Vec2 centre(103.7, -41.2), half(15.0, 9.0);
  grid.reset(centre, half, 0.8);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.3, 1.3);  // up to 30 % beyond the window
  std::vector<Vec2> points;
  int hits = 0, queries = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec2 p = centre + Vec2(half.x() * u(rng), half.y() * u(rng));
    grid.add(p);
    points.push_back(p);
    for (int k = 0; k < 20; ++k) {
      const Vec2 q = centre + Vec2(half.x() * u(rng), half.y() * u(rng));
      for (const double r : {0.8, 0.5, 0.05}) {
        const bool expected = bruteWithin(points, q, r);
        ASSERT_EQ(grid.anyWithin(q, r), expected) << "query (" << q.x() << ", " << q.y() << ")";
        hits += expected ? 1 : 0;
        ++queries;
      }
    }
  }
  EXPECT_GT(hits, queries / 10);  // both outcomes are exercised
  EXPECT_LT(hits, queries);
}

TEST(NodeGridTest, DistanceEqualToTheRadiusIsNotWithin) {
  NodeGrid grid;
  grid.reset(Vec2::Zero(), Vec2(5.0, 5.0), 1.0);
  grid.add(Vec2(0.5, 0.5));
  EXPECT_FALSE(grid.anyWithin(Vec2(1.5, 0.5), 1.0));
  EXPECT_TRUE(grid.anyWithin(Vec2(1.49, 0.5), 1.0));
  // Across a bucket border and from far outside the grid (clamped into the border buckets).
  grid.add(Vec2(-7.0, 0.0));
  EXPECT_TRUE(grid.anyWithin(Vec2(-7.5, 0.3), 1.0));
  EXPECT_FALSE(grid.anyWithin(Vec2(-9.0, 0.0), 1.0));
  EXPECT_FALSE(grid.anyWithin(Vec2(std::nan(""), 0.0), 1.0));
}

TEST(NodeGridTest, ResetForgetsThePointsAndATinyCellIsCapped) {
  NodeGrid grid;
  grid.reset(Vec2::Zero(), Vec2(15.0, 15.0), 0.8);
  grid.add(Vec2(1.0, 1.0));
  grid.reset(Vec2::Zero(), Vec2(15.0, 15.0), 1e-9);
  EXPECT_FALSE(grid.anyWithin(Vec2(1.0, 1.0), 1e-9));
  EXPECT_GE(grid.cell(), 30.0 / 256.0);
}

}  // namespace
}  // namespace gg::planners
