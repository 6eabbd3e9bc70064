#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gg/hull/delaunay_2d.h"

namespace gg::hull {
namespace {

// > 0 when d lies strictly inside the circle through the CCW triangle (a, b, c). Exact in int64
// for |coordinates| < 2^12.
std::int64_t inCircle(const SitePoint& a, const SitePoint& b, const SitePoint& c,
                      const SitePoint& d) {
  const std::int64_t ax = a.x - d.x, ay = a.y - d.y;
  const std::int64_t bx = b.x - d.x, by = b.y - d.y;
  const std::int64_t cx = c.x - d.x, cy = c.y - d.y;
  return (ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay) +
         (cx * cx + cy * cy) * (ax * by - bx * ay);
}

// Number of sites on the convex hull boundary (collinear boundary points included).
std::size_t hullBoundaryCount(const std::vector<SitePoint>& s) {
  std::size_t h = 0;
  for (const SitePoint& p : s) {
    // p is on the boundary iff some line through p has every site on one closed side; for a
    // finite set it suffices to try the lines through p and each other site.
    bool boundary = false;
    for (const SitePoint& q : s) {
      if (q == p || boundary) continue;
      bool left = true, right = true;
      for (const SitePoint& r : s) {
        const std::int64_t o = orient2d(p, q, r);
        left = left && o >= 0;
        right = right && o <= 0;
      }
      boundary = left || right;
    }
    if (boundary) ++h;
  }
  return h;
}

__extension__ typedef __int128 HullArea;
HullArea doubledHullArea(std::vector<SitePoint> s) {
  std::sort(s.begin(), s.end());
  std::vector<SitePoint> h;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = h.size();
    for (const SitePoint& p : s) {
      while (h.size() >= base + 2 && orient2d(h[h.size() - 2], h.back(), p) <= 0) h.pop_back();
      h.push_back(p);
    }
    h.pop_back();
    std::reverse(s.begin(), s.end());
  }
  HullArea a = 0;
  for (std::size_t i = 1; i + 1 < h.size(); ++i) a += orient2d(h[0], h[i], h[i + 1]);
  return a;
}

__extension__ using Int128 = __int128;

// Checks that dt is a triangulation of its sites: CCW triangles, every directed edge used once,
// symmetric neighbour links, 2n - 2 - h triangles, h twin-less edges and the convex hull's area.
// Exact for any coordinates within the accepted range.
void expectTriangulation(const Triangulation& dt) {
  const auto& s = dt.sites;
  const std::size_t n = s.size();
  std::set<std::pair<int, int>> directed;
  Int128 area = 0;
  std::size_t twinless = 0;
  std::vector<char> used(n, 0);
  for (std::size_t ti = 0; ti < dt.triangles.size(); ++ti) {
    const Triangle& t = dt.triangles[ti];
    const std::int64_t o = orient2d(s[t.v[0]], s[t.v[1]], s[t.v[2]]);
    ASSERT_GT(o, 0) << "triangle " << ti << " is not CCW";
    area += o;
    for (int i = 0; i < 3; ++i) {
      used[t.v[i]] = 1;
      const int from = t.v[(i + 1) % 3], to = t.v[(i + 2) % 3];
      ASSERT_TRUE(directed.insert({from, to}).second) << "directed edge used twice";
      if (t.nbr[i] < 0) {
        ++twinless;
        continue;
      }
      const Triangle& g = dt.triangles[t.nbr[i]];
      bool back = false;
      for (int k = 0; k < 3; ++k) {
        back = back || (g.nbr[k] == static_cast<int>(ti) && g.v[(k + 1) % 3] == to &&
                        g.v[(k + 2) % 3] == from);
      }
      EXPECT_TRUE(back) << "neighbour link is not symmetric";
    }
  }
  const std::size_t h = hullBoundaryCount(s);
  EXPECT_EQ(dt.triangles.size(), 2 * n - 2 - h);
  EXPECT_EQ(twinless, h);
  EXPECT_TRUE(area == doubledHullArea(s));
  EXPECT_TRUE(std::all_of(used.begin(), used.end(), [](char u) { return u != 0; }));
}

// expectTriangulation, every circumcircle empty, and every triangle whose circumcircle has no
// other site inside or on it present (those are in every Delaunay triangulation). The naive
// oracle tries all O(n^3) triples against all sites. Small coordinates only (int64 inCircle).
void expectDelaunay(const Triangulation& dt) {
  expectTriangulation(dt);
  const auto& s = dt.sites;
  const std::size_t n = s.size();
  std::set<std::tuple<int, int, int>> ours;
  for (const Triangle& t : dt.triangles) {
    for (std::size_t d = 0; d < n; ++d) {
      EXPECT_LE(inCircle(s[t.v[0]], s[t.v[1]], s[t.v[2]], s[d]), 0)
          << "site " << d << " inside a circumcircle";
    }
    std::array<int, 3> key = t.v;
    std::sort(key.begin(), key.end());
    ours.insert({key[0], key[1], key[2]});
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        SitePoint a = s[i], b = s[j], c = s[k];
        const std::int64_t o = orient2d(a, b, c);
        if (o == 0) continue;
        if (o < 0) std::swap(b, c);
        bool strict = true;
        for (std::size_t d = 0; d < n && strict; ++d) {
          if (d == i || d == j || d == k) continue;
          strict = inCircle(a, b, c, s[d]) < 0;
        }
        if (strict) {
          EXPECT_TRUE(ours.count({static_cast<int>(i), static_cast<int>(j), static_cast<int>(k)}))
              << "missing the Delaunay triangle " << i << " " << j << " " << k;
        }
      }
    }
  }
}

TEST(DelaunayTest, FewerThanThreePointsGiveNoTriangles) {
  EXPECT_TRUE(delaunay({}).triangles.empty());
  EXPECT_TRUE(delaunay({{1, 2}}).triangles.empty());
  const Triangulation dt = delaunay({{5, 5}, {1, 2}});
  EXPECT_TRUE(dt.triangles.empty());
  ASSERT_EQ(dt.sites.size(), 2u);
  EXPECT_EQ(dt.sites[0], (SitePoint{1, 2}));
}

TEST(DelaunayTest, CollinearPointsGiveNoTriangles) {
  std::vector<SitePoint> p;
  for (int i = 0; i < 10; ++i) p.push_back({3 * i, -2 * i});
  const Triangulation dt = delaunay(p);
  EXPECT_TRUE(dt.triangles.empty());
  EXPECT_EQ(dt.sites.size(), 10u);
}

TEST(DelaunayTest, DuplicatesAreRemoved) {
  const Triangulation dt = delaunay({{0, 0}, {10, 0}, {0, 0}, {0, 10}, {10, 0}});
  EXPECT_EQ(dt.sites.size(), 3u);
  ASSERT_EQ(dt.triangles.size(), 1u);
  expectDelaunay(dt);
  // Three copies of one point plus one other: a segment, no triangle.
  EXPECT_TRUE(delaunay({{4, 4}, {4, 4}, {4, 4}, {9, 9}}).triangles.empty());
}

TEST(DelaunayTest, SingleTriangleIsCcwForEitherInputOrder) {
  for (const auto& in : {std::vector<SitePoint>{{0, 0}, {10, 0}, {0, 10}},
                         std::vector<SitePoint>{{0, 10}, {10, 0}, {0, 0}}}) {
    const Triangulation dt = delaunay(in);
    ASSERT_EQ(dt.triangles.size(), 1u);
    const Triangle& t = dt.triangles[0];
    EXPECT_GT(orient2d(dt.sites[t.v[0]], dt.sites[t.v[1]], dt.sites[t.v[2]]), 0);
    EXPECT_EQ(t.nbr, (std::array<int, 3>{-1, -1, -1}));
  }
}

TEST(DelaunayTest, LatticeCellsAreSplitByTheFanRule) {
  std::vector<SitePoint> p;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) p.push_back({1000 * i, 1000 * j});
  }
  const Triangulation dt = delaunay(p);
  EXPECT_EQ(dt.triangles.size(), 18u);  // 2n - 2 - h = 32 - 2 - 12
  expectDelaunay(dt);
  // Every unit square is cut by the diagonal from its smallest-id (lower-left) corner.
  for (const Triangle& t : dt.triangles) {
    const int lo = *std::min_element(t.v.begin(), t.v.end());
    EXPECT_EQ(t.v[0], lo);
  }
}

TEST(DelaunayTest, TwelveCocircularPointsFanFromTheSmallestId) {
  std::vector<SitePoint> p;
  for (int x = -5; x <= 5; ++x) {
    for (int y = -5; y <= 5; ++y) {
      if (x * x + y * y == 25) p.push_back({x, y});
    }
  }
  ASSERT_EQ(p.size(), 12u);
  const Triangulation dt = delaunay(p);
  ASSERT_EQ(dt.triangles.size(), 10u);
  for (const Triangle& t : dt.triangles) EXPECT_EQ(t.v[0], 0);
  expectDelaunay(dt);
}

TEST(DelaunayTest, InputOrderDoesNotMatter) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 20);
  std::vector<SitePoint> p;
  for (int i = 0; i < 60; ++i) p.push_back({u(rng) * 250, u(rng) * 250});
  const Triangulation ref = delaunay(p);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(p.begin(), p.end(), rng);
    const Triangulation dt = delaunay(p);
    ASSERT_EQ(dt.sites, ref.sites);
    ASSERT_EQ(dt.triangles.size(), ref.triangles.size());
    for (std::size_t t = 0; t < dt.triangles.size(); ++t) {
      EXPECT_EQ(dt.triangles[t].v, ref.triangles[t].v);
      EXPECT_EQ(dt.triangles[t].nbr, ref.triangles[t].nbr);
    }
  }
}

TEST(DelaunayTest, MatchesTheEmptyCircleOracleOnSmallRandomSets) {
  std::mt19937 rng(20240601);
  for (int trial = 0; trial < 300; ++trial) {
    // Small ranges make many collinear and cocircular subsets.
    const int range = trial % 3 == 0 ? 6 : (trial % 3 == 1 ? 30 : 1000);
    std::uniform_int_distribution<int> u(-range, range);
    std::uniform_int_distribution<int> count(3, 24);
    std::vector<SitePoint> p;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) p.push_back({u(rng), u(rng)});
    const Triangulation dt = delaunay(p);
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    if (dt.triangles.empty()) {
      // Only when the distinct sites are < 3 or collinear.
      bool collinear = true;
      for (std::size_t i = 2; i < dt.sites.size(); ++i) {
        collinear = collinear && orient2d(dt.sites[0], dt.sites[1], dt.sites[i]) == 0;
      }
      EXPECT_TRUE(collinear);
      continue;
    }
    expectDelaunay(dt);
  }
}

// The triangles as a set: each rotated to start at its smallest id, then sorted.
std::vector<std::array<int, 3>> triangleSet(const Triangulation& dt) {
  std::vector<std::array<int, 3>> out;
  for (const Triangle& t : dt.triangles) {
    std::array<int, 3> v = t.v;
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The sweep against Boost.Polygon's Voronoi dual (the reference): the same sites and the same
// triangle set, cocircular polygons split alike, on sets like the hull's (sites on the 0.5 m
// down-sampling lattice, hundreds of them), on dense small-range sets full of collinear and
// cocircular subsets, and on unconstrained random sets.
TEST(DelaunayTest, SweepMatchesTheVoronoiDual) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 400; ++trial) {
    const int kind = trial % 4;
    const int range = kind == 0 ? 8 : (kind == 1 ? 60 : (kind == 2 ? 30000 : 1000000));
    std::uniform_int_distribution<int> u(-range, range);
    std::uniform_int_distribution<int> count(3, kind == 1 ? 900 : 200);
    const int step = kind == 1 ? 500 : 1;  // lattice of 0.5 m in millimetres
    std::vector<SitePoint> p;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) p.push_back({u(rng) * step, u(rng) * step});
    SCOPED_TRACE(testing::Message() << "trial " << trial << ", " << n << " points");
    const Triangulation fast = delaunay(p);
    const Triangulation ref = delaunayVoronoi(p);
    ASSERT_EQ(fast.sites, ref.sites);
    ASSERT_EQ(triangleSet(fast), triangleSet(ref));
    // The full triangulation check is cubic in the sites; the small sets get it.
    if (fast.sites.size() <= 60) expectTriangulation(fast);
  }
}

TEST(DelaunayTest, StaysATriangulationFarFromTheOrigin) {
  // Near 1,000 km the double circle centres of distinct, nearly cocircular site triples can agree
  // within Boost.Polygon's 128-ULP vertex merge; the result must still be a triangulation.
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    std::uniform_int_distribution<int> u(0, trial % 2 ? 2000000 : 20000);
    const int base = trial % 4 < 2 ? 999000000 : -999000000;
    std::vector<SitePoint> p;
    for (int i = 0; i < 4 + trial % 40; ++i) {
      const int t = u(rng);
      // Every third set is nearly collinear.
      p.push_back(trial % 3 == 0 ? SitePoint{base + t, base + t / 3 + static_cast<int>(rng() % 3)}
                                 : SitePoint{base + u(rng), base - u(rng)});
    }
    SCOPED_TRACE(testing::Message() << "trial " << trial);
    expectTriangulation(delaunay(p));
  }
}

}  // namespace
}  // namespace gg::hull
