// The planner's spacing grid against the brute-force test it replaced (the oracle).
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gg/planners/support/node_grid.h"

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

// The test's own oracle: smallest squared distance, ties to the first point added.
int bruteNearest(const std::vector<Vec2>& points, const Vec2& q) {
  int best = -1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d2 = (points[i] - q).squaredNorm();
    if (best < 0 || d2 < (points[best] - q).squaredNorm()) best = static_cast<int>(i);
  }
  return best;
}

TEST(NodeGridTest, NearestIsTheScansPointWithTiesToTheOldest) {
  // Near the origin and at far coordinates (the far-problem benchmark's scale), with dense and
  // sparse points: dense points end the ring search early, a few points far apart make it run
  // out of blocks and scan, points beyond the window sit in border blocks, and in the small grid
  // and with many points the rings reach every block.
  for (const Vec2& centre : {Vec2(3.1, -4.7), Vec2(600000.0, 5000001.0)}) {
    for (const auto& [half, count] :
         {std::pair(Vec2(15.0, 9.0), 3), std::pair(Vec2(15.0, 9.0), 40),
          std::pair(Vec2(15.0, 9.0), 600), std::pair(Vec2(2.0, 1.5), 90)}) {
      NodeGrid grid;
      grid.reset(centre, half, 0.8);
      EXPECT_EQ(grid.nearest(centre), -1);
      std::mt19937 rng(count);
      std::uniform_real_distribution<double> u(-1.3, 1.3);
      std::vector<Vec2> points;
      for (int i = 0; i < count; ++i) {
        // Every fifth point on a 0.4 m lattice and every seventh a repeat: equal distances.
        Vec2 p = centre + Vec2(half.x() * u(rng), half.y() * u(rng));
        if (i % 5 == 0) p = centre + 0.4 * (Vec2(u(rng), u(rng)) * 20.0).array().round().matrix();
        if (i % 7 == 6) p = points[i / 2];
        grid.add(p);
        points.push_back(p);
      }
      ASSERT_EQ(grid.size(), points.size());
      for (int k = 0; k < 3000; ++k) {
        Vec2 q = centre + Vec2(1.5 * half.x() * u(rng), 1.5 * half.y() * u(rng));
        if (k % 3 == 0) q = centre + 0.2 * (Vec2(u(rng), u(rng)) * 40.0).array().round().matrix();
        if (k % 11 == 0) q = centre + 8.0 * Vec2(half.x() * u(rng), half.y() * u(rng));
        const int expected = bruteNearest(points, q);
        ASSERT_EQ(grid.nearest(q), expected) << "query (" << q.x() << ", " << q.y() << ")";
        ASSERT_EQ(grid.nearestByScan(q), expected);
      }
      EXPECT_EQ(grid.nearest(Vec2(std::nan(""), 0.0)), 0);  // as the scan: no d2 < infinity
    }
  }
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
