#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "support/hull_checks.h"
#include <gtest/gtest.h>

#include "gg/hull/chi_shape.h"

namespace gg::hull {
namespace {

std::vector<SitePoint> chiRing(const std::vector<SitePoint>& points, double r) {
  const Triangulation dt = delaunay(points);
  std::vector<SitePoint> ring;
  for (int id : chiShape(dt, r)) ring.push_back(dt.sites[static_cast<std::size_t>(id)]);
  return ring;
}

// Lattice points (metres → mm at `pitch_mm`) along axis-aligned segments between consecutive
// corners, each corner once: the expected ring of a rectilinear lattice shape.
std::vector<SitePoint> outline(const std::vector<std::pair<int, int>>& corners, int pitch_mm) {
  std::vector<SitePoint> ring;
  for (std::size_t c = 0; c < corners.size(); ++c) {
    auto [x, y] = corners[c];
    const auto [tx, ty] = corners[(c + 1) % corners.size()];
    while (x != tx || y != ty) {
      ring.push_back({x * pitch_mm, y * pitch_mm});
      x += (tx > x) - (tx < x);
      y += (ty > y) - (ty < y);
    }
  }
  return ring;
}

template <typename Inside>
std::vector<SitePoint> lattice(int nx, int ny, int pitch_mm, Inside inside) {
  std::vector<SitePoint> p;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      if (inside(i, j)) p.push_back({i * pitch_mm, j * pitch_mm});
    }
  }
  return p;
}

void expectValidRing(const std::vector<SitePoint>& points, const std::vector<SitePoint>& ring) {
  EXPECT_EQ(test::simplicityProblem(ring), "");
  EXPECT_GT(test::doubledArea(ring), 0);
  for (const SitePoint& p : points) EXPECT_NE(test::sideOf(ring, p), test::Side::kOutside);
}

TEST(ChiShapeTest, SquareWithNotchFollowsTheNotch) {
  // 11 x 11 lattice at 1 m, notch x in [4, 6], y >= 6 removed: the notch opening is 4 m > R.
  const auto pts =
      lattice(10, 10, 1000, [](int i, int j) { return !(i >= 4 && i <= 6 && j >= 6); });
  const std::vector<SitePoint> ring = chiRing(pts, 1.2);
  EXPECT_EQ(ring,
            outline({{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 5}, {3, 5}, {3, 10}, {0, 10}}, 1000));
  expectValidRing(pts, ring);
}

TEST(ChiShapeTest, NotchNarrowerThanRIsBridged) {
  const auto pts =
      lattice(10, 10, 1000, [](int i, int j) { return !(i >= 4 && i <= 6 && j >= 6); });
  // The opening (3,10)-(7,10) is 4 m <= R = 4: kept, so the hull is the convex square.
  std::vector<SitePoint> expected = outline({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 1000);
  expected.erase(
      std::remove_if(expected.begin(), expected.end(),
                     [](const SitePoint& p) { return p.y == 10000 && p.x >= 4000 && p.x <= 6000; }),
      expected.end());
  EXPECT_EQ(chiRing(pts, 4.0), expected);
}

TEST(ChiShapeTest, LShapeFollowsTheInnerCorner) {
  const auto pts = lattice(10, 10, 1000, [](int i, int j) { return i <= 3 || j <= 3; });
  const std::vector<SitePoint> ring = chiRing(pts, 1.2);
  EXPECT_EQ(ring, outline({{0, 0}, {10, 0}, {10, 3}, {3, 3}, {3, 10}, {0, 10}}, 1000));
  expectValidRing(pts, ring);
}

TEST(ChiShapeTest, CorridorKeepsItsWalls) {
  // A 20 m x 2 m corridor sampled every 0.5 m: all boundary edges are 0.5 m <= R.
  const auto pts = lattice(40, 4, 500, [](int, int) { return true; });
  const std::vector<SitePoint> ring = chiRing(pts, 1.2);
  EXPECT_EQ(ring, outline({{0, 0}, {40, 0}, {40, 4}, {0, 4}}, 500));
}

TEST(ChiShapeTest, EdgesOfExactlyRAreKept) {
  const auto pts = lattice(2, 2, 1000, [](int, int) { return true; });
  // R = 1 m: every boundary edge has length exactly R, nothing is eroded (strict >).
  EXPECT_EQ(chiRing(pts, 1.0).size(), 8u);
  // A hair below, the erosion reaches the centre point.
  const std::vector<SitePoint> ring = chiRing(pts, 0.999);
  EXPECT_EQ(ring.size(), 9u);
  expectValidRing(pts, ring);
}

TEST(ChiShapeTest, EqualLengthsAreTakenBySmallerEndpointIdsFirst) {
  // Big triangle with one interior point; two boundary edges of equal length compete for it.
  // Ids: (0,0)=0, (2,1.5)=1, (2,4)=2, (4,0)=3. Edge {0,2} goes before {2,3}.
  const std::vector<SitePoint> pts = {{4000, 0}, {2000, 4000}, {0, 0}, {2000, 1500}};
  const Triangulation dt = delaunay(pts);
  EXPECT_EQ(chiShape(dt, 1.0), (std::vector<int>{0, 3, 2, 1}));
}

TEST(ChiShapeTest, LargeRGivesTheConvexHullWithCollinearPoints) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> u(0, 40);
  std::vector<SitePoint> pts;
  for (int i = 0; i < 200; ++i) pts.push_back({u(rng) * 100, u(rng) * 100});
  const Triangulation dt = delaunay(pts);
  const std::vector<int> ids = chiShape(dt, 1e5);
  std::set<int> ring(ids.begin(), ids.end());
  // Exactly the sites with no other site on one open side of some line through them.
  for (std::size_t p = 0; p < dt.sites.size(); ++p) {
    bool boundary = false;
    for (std::size_t q = 0; q < dt.sites.size() && !boundary; ++q) {
      if (q == p) continue;
      bool left = true, right = true;
      for (const SitePoint& r : dt.sites) {
        const auto o = orient2d(dt.sites[p], dt.sites[q], r);
        left = left && o >= 0;
        right = right && o <= 0;
      }
      boundary = left || right;
    }
    EXPECT_EQ(ring.count(static_cast<int>(p)) == 1, boundary) << "site " << p;
  }
}

TEST(ChiShapeTest, TinyRErodesAsFarAsRegularityAllows) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(-3000, 3000);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<SitePoint> pts;
    for (int i = 0; i < 80; ++i) pts.push_back({u(rng), u(rng)});
    const std::vector<SitePoint> ring = chiRing(pts, 0.001);
    expectValidRing(pts, ring);
  }
}

TEST(ChiShapeTest, DegenerateTriangulations) {
  EXPECT_TRUE(chiShape(delaunay({}), 1.2).empty());
  EXPECT_EQ(chiShape(delaunay({{5, 5}}), 1.2), (std::vector<int>{0}));
  EXPECT_EQ(chiShape(delaunay({{5, 5}, {1, 1}}), 1.2), (std::vector<int>{0, 1}));
  std::vector<SitePoint> line;
  for (int i = 0; i < 7; ++i) line.push_back({-1000 * i, 500 * i});
  const Triangulation dt = delaunay(line);
  const std::vector<int> ring = chiShape(dt, 1.2);
  ASSERT_EQ(ring, (std::vector<int>{0, 6}));
  EXPECT_EQ(dt.sites[0], (SitePoint{-6000, 3000}));
  EXPECT_EQ(dt.sites[6], (SitePoint{0, 0}));
}

TEST(ChiShapeTest, NoVertexRepeatsAndTheRingStartsAtTheSmallestId) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> u(0, 30);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<SitePoint> pts;
    for (int i = 0; i < 150; ++i) pts.push_back({u(rng) * 250, u(rng) * 250});
    const Triangulation dt = delaunay(pts);
    const std::vector<int> ring = chiShape(dt, 0.3 + 0.05 * trial);
    ASSERT_FALSE(ring.empty());
    EXPECT_EQ(ring.front(), *std::min_element(ring.begin(), ring.end()));
    EXPECT_EQ(std::set<int>(ring.begin(), ring.end()).size(), ring.size());
  }
}

TEST(ChiShapeTest, NegativeOrNanRActsAsZero) {
  const auto pts = lattice(3, 3, 1000, [](int, int) { return true; });
  const Triangulation dt = delaunay(pts);
  EXPECT_EQ(chiShape(dt, -1.0), chiShape(dt, 0.0));
  EXPECT_EQ(chiShape(dt, std::nan("")), chiShape(dt, 0.0));
}

}  // namespace
}  // namespace gg::hull
