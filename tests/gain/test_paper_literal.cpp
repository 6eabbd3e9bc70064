// The project's Graph Gain against the paper's Algorithms 3-4 taken literally
// (paper_literal_gain.h), on hand-made cases: each test shows one place where the default
// (`nearest`) and the printed algorithm agree or differ, and why. Summary (cell → paper vs ours):
//
// | case                                     | Algorithms 3-4        | default `nearest`          |
// |------------------------------------------|-----------------------|----------------------------|
// | v inside a convex hull, generic ray      | edge crossed decides  | same                       |
// | ray crosses an occupied wall, then a     | depends on where the  | blocked for every indexing |
// |   passable one (slit room)               |   ring starts         |   (nearest crossing)       |
// | ray through a hull vertex                | not counted (strict   | counted iff every edge     |
// |                                          |   signs miss it)      |   through the vertex passes|
// | ray along an edge (collinear)            | not counted           | counted iff tied edges pass|
// | v on the boundary, cell outward          | not counted (own edges| counted iff the edges      |
// |                                          |   have zero cross)    |   through v pass           |
// | v outside, cell outward                  | not counted           | nearest edge decides       |
// | v outside, ray through the hull          | first edge in order   | nearest (entry) edge       |
// | cell centre on the boundary              | PNPOLY: by orientation| never counts               |
// | degenerate hull (< 3 vertices)           | only cells behind a   | everything in range counts |
// |                                          |   passable segment    |   (no edge blocks)         |
//
// Why the default differs: the nearest crossing is where the view leaves the explored region, so
// it does not depend on how the ring is indexed or oriented, and the closed, exact crossing test
// does not let a ray slip through a vertex or along an edge. `first_in_order` keeps only the
// order dependence of Algorithm 4 (and its own order: edge i is vertex i → i + 1), with the
// project's crossing test, boundary rule and exit rule; it is not Algorithm 4 literally either.
#include <cstddef>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "gain/graph_gain_cases.h"
#include "gain/paper_literal_gain.h"
#include <gtest/gtest.h>

#include "gg/gain/graph_gain.h"

namespace gg::gain::test {
namespace {

std::int64_t paperColumns(const hull::LabeledPolygon& p, const Vec2& v, const GainConfig& c) {
  return paperLiteralColumns(p, Vec3(v.x(), v.y(), 0.75), c, 0.3, std::nullopt);
}

TEST(PaperLiteralTest, AgreesOnAConvexHullSeenFromInside) {
  // A passable gap in the right wall; no ray from the centre to a cell centre passes through a
  // vertex, except the diagonals, whose corners are occupied for both.
  const auto p =
      polygon({{-1, -1}, {1, -1}, {1, -0.5}, {1, 0.5}, {1, 1}, {-1, 1}}, {O, O, S, S, O, O});
  const std::int64_t ours = columns(p, Vec2::Zero(), config());
  EXPECT_GT(ours, 0);
  EXPECT_EQ(paperColumns(p, Vec2::Zero(), config()), ours);
}

TEST(PaperLiteralTest, FirstEdgeInOrderDependsOnWhereTheRingStarts) {
  // The ray crosses the slit's two occupied walls, then the passable right wall.
  const Vec2 v(1.0, 1.5), c(7.1, 1.5);
  std::set<bool> paper;
  for (std::size_t r = 0; r < 8; ++r) {
    paper.insert(paperLiteralCellCounts(slitRoom(r), v, c));
    EXPECT_FALSE(cellCounts(slitRoom(r), v, c, config(CrossingRule::kNearest, {}, 6.5))) << r;
  }
  EXPECT_EQ(paper, (std::set<bool>{false, true}));
  // Ring from (0, 0): the right wall (P_2, P_1) is tested before the slit: counted.
  EXPECT_TRUE(paperLiteralCellCounts(slitRoom(0), v, c));
  // Ring from (2.9, 0.5): the slit's left wall (P_1, P_0) comes first: not counted.
  EXPECT_FALSE(paperLiteralCellCounts(slitRoom(5), v, c));
  // Ring from (6, 2): Algorithm 4 starts with the closing edge (P_0, P_7), the right wall, while
  // first_in_order starts with edge 0 = (P_0, P_1) and meets the slit first.
  EXPECT_TRUE(paperLiteralCellCounts(slitRoom(2), v, c));
  EXPECT_FALSE(cellCounts(slitRoom(2), v, c, config(CrossingRule::kFirstInOrder, {}, 6.5)));
}

TEST(PaperLiteralTest, RayThroughAVertexIsMissedByTheStrictSignTest) {
  // All-passable square seen from its centre: the rays to the diagonal cells pass exactly
  // through the corners, where both sign products are 0.
  const auto p = polygon(kSquare, {S, S, S, S});
  EXPECT_FALSE(paperLiteralCellCounts(p, Vec2::Zero(), Vec2(1.1, 1.1)));
  EXPECT_TRUE(cellCounts(p, Vec2::Zero(), Vec2(1.1, 1.1), config()));
  EXPECT_TRUE(paperLiteralCellCounts(p, Vec2::Zero(), Vec2(1.1, 0.9)));
  // Within 2 m: (±1.1, ±1.1) and (±1.3, ±1.3), 8 cells lost.
  EXPECT_EQ(paperColumns(p, Vec2::Zero(), config()), columns(p, Vec2::Zero(), config()) - 8);
}

TEST(PaperLiteralTest, RayAlongAnEdgeIsMissed) {
  // From (0, 0.1) the ray y = 0.1 touches the corner (1, 0.1) and runs along the edge to
  // (2, 0.1): every cross product with those edges is 0.
  const auto p =
      polygon({{-1, -1}, {2, -1}, {2, 0.1}, {1, 0.1}, {1, 1}, {-1, 1}}, {S, S, S, S, S, S});
  const Vec2 v(0.0, 0.1), c(2.3, 0.1);
  EXPECT_FALSE(paperLiteralCellCounts(p, v, c));
  EXPECT_TRUE(cellCounts(p, v, c, config(CrossingRule::kNearest, {}, 2.5)));
}

TEST(PaperLiteralTest, ViewpointOnTheBoundaryHasNoOutwardGain) {
  const auto p = polygon(kSquare, {S, S, S, S});
  // On a vertex and on an edge: the edges through v give a zero cross product, nothing else is
  // crossed, so Algorithm 4 never returns True.
  EXPECT_FALSE(paperLiteralCellCounts(p, Vec2(1.0, 1.0), Vec2(1.3, 1.3)));
  EXPECT_TRUE(cellCounts(p, Vec2(1.0, 1.0), Vec2(1.3, 1.3), config()));
  EXPECT_FALSE(paperLiteralCellCounts(p, Vec2(1.0, 0.0), Vec2(1.3, 0.1)));
  EXPECT_TRUE(cellCounts(p, Vec2(1.0, 0.0), Vec2(1.3, 0.1), config()));
  // From the corner no cell beyond the far edges is within 2 m: the paper's gain is 0.
  EXPECT_EQ(paperColumns(p, Vec2(1.0, 1.0), config()), 0);
  EXPECT_GT(columns(p, Vec2(1.0, 1.0), config()), 0);
  // Through the interior both let the far (left) edge decide.
  const auto q = polygon(kSquare, {S, O, O, S});
  EXPECT_TRUE(paperLiteralCellCounts(q, Vec2(1.0, 0.0), Vec2(-1.3, 0.1)));
  EXPECT_TRUE(
      cellCounts(q, Vec2(1.0, 0.0), Vec2(-1.3, 0.1), config(CrossingRule::kNearest, {}, 2.5)));
}

TEST(PaperLiteralTest, ViewpointOutsideTheHull) {
  // v = (1.5, 0) right of the square (the down-sampling can leave a node there).
  const Vec2 v(1.5, 0.0);
  const auto right_open = polygon(kSquare, {O, S, S, O});
  EXPECT_FALSE(paperLiteralCellCounts(right_open, v, Vec2(2.1, 0.1)));
  EXPECT_TRUE(cellCounts(right_open, v, Vec2(2.1, 0.1), config()));
  // Through the hull: Algorithm 4 meets the left edge (P_0, P_3) first and it is passable; the
  // ray enters through the occupied right edge, which the nearest rule takes.
  const auto left_open = polygon(kSquare, {S, O, O, S});
  EXPECT_TRUE(paperLiteralCellCounts(left_open, v, Vec2(-1.3, 0.1)));
  EXPECT_FALSE(cellCounts(left_open, v, Vec2(-1.3, 0.1), config(CrossingRule::kNearest, {}, 3.0)));
}

// A U: two arms x in [-2, -0.9] and [0.9, 2] joined below y = -1; the slot between the arms is
// outside. Everything passable.
hull::LabeledPolygon uShape() {
  return polygon({{-2, -2}, {2, -2}, {2, 1}, {0.9, 1}, {0.9, -1}, {-0.9, -1}, {-0.9, 1}, {-2, 1}},
                 {S, S, S, S, S, S, S, S});
}

TEST(PaperLiteralTest, CellOnTheBoundaryCountsByItsEdgesOrientation) {
  const auto p = uShape();
  const GainConfig c = config(CrossingRule::kNearest, {}, 2.5);
  // From the right arm across the slot to (-0.9, 0.1), on the left arm's wall: PNPOLY puts a
  // point on an edge on the edge's right (here: outside), the wall itself is not crossed
  // strictly, and the passable wall of the right arm decides: counted.
  EXPECT_TRUE(paperLiteralCellCounts(p, Vec2(1.5, 0.1), Vec2(-0.9, 0.1)));
  // The mirror image: (0.9, 0.1) on the right arm's wall is "inside" for PNPOLY: not counted.
  EXPECT_FALSE(paperLiteralCellCounts(p, Vec2(-1.5, 0.1), Vec2(0.9, 0.1)));
  // The project: a cell on the boundary never counts, from either side.
  EXPECT_FALSE(cellCounts(p, Vec2(1.5, 0.1), Vec2(-0.9, 0.1), c));
  EXPECT_FALSE(cellCounts(p, Vec2(-1.5, 0.1), Vec2(0.9, 0.1), c));
  // A cell strictly inside the slot counts for both, from either side.
  EXPECT_TRUE(paperLiteralCellCounts(p, Vec2(1.5, 0.1), Vec2(-0.7, 0.1)));
  EXPECT_TRUE(paperLiteralCellCounts(p, Vec2(-1.5, 0.1), Vec2(0.7, 0.1)));
  EXPECT_TRUE(cellCounts(p, Vec2(1.5, 0.1), Vec2(-0.7, 0.1), c));
  EXPECT_TRUE(cellCounts(p, Vec2(-1.5, 0.1), Vec2(0.7, 0.1), c));
}

TEST(PaperLiteralTest, DegenerateHullsCountNothingOrOnlyBehindTheSegment) {
  const Vec2 v(0.3, 0.1);
  const auto all = static_cast<std::int64_t>(disc(v, 2.0).size());
  // No edge, or only zero-length ones: Algorithm 4 never returns True. An occupied segment
  // blocks what it crosses, and nothing else is crossed.
  for (const auto& p :
       {polygon({}, {}), polygon({{0, 0}}, {S}), polygon({{0, 0}, {3, 0}}, {O, O})}) {
    EXPECT_EQ(paperColumns(p, v, config()), 0) << p.size() << " vertices";
    EXPECT_EQ(columns(p, v, config()), all) << p.size() << " vertices";
  }
  // A passable segment: only the cells behind it (y < 0, ray crossing it strictly) count.
  const auto seg = polygon({{0, 0}, {3, 0}}, {S, S});
  std::int64_t behind = 0;
  for (const Vec2& c : disc(v, 2.0)) {
    // The ray from (0.3, 0.1) meets y = 0 at x = 0.3 + (c.x - 0.3) * 0.1 / (0.1 - c.y).
    const double x = 0.3 + (c.x() - 0.3) * 0.1 / (0.1 - c.y());
    behind += c.y() < 0 && x > 0 && x < 3 ? 1 : 0;
  }
  EXPECT_GT(behind, 0);
  EXPECT_EQ(paperColumns(seg, v, config()), behind);
  EXPECT_EQ(columns(seg, v, config()), all);
}

// Whether the segment v → c passes through a vertex of the ring (exactly, mm lattice).
bool throughAVertex(const hull::LabeledPolygon& p, const Vec2& v, const Vec2& c) {
  const MmPoint a{toMm(v.x()), toMm(v.y())};
  const MmPoint b{toMm(c.x()), toMm(c.y())};
  for (const Vec2& q : p.vertices) {
    const MmPoint m{toMm(q.x()), toMm(q.y())};
    const Wide dot =
        static_cast<Wide>(m.x - a.x) * (b.x - a.x) + static_cast<Wide>(m.y - a.y) * (b.y - a.y);
    const Wide len2 =
        static_cast<Wide>(b.x - a.x) * (b.x - a.x) + static_cast<Wide>(b.y - a.y) * (b.y - a.y);
    if (cross(a, m, b) == 0 && dot >= 0 && dot <= len2) return true;
  }
  return false;
}

TEST(PaperLiteralTest, OnRandomConvexHullsOnlyRaysThroughVerticesDiffer) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0, vertex_rays = 0, differing = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // A convex polygon: 5-10 vertices on a circle of radius 1-1.6 m at increasing angles,
    // snapped to 0.1 m half the time so that rays through vertices occur.
    const int n = 5 + trial % 6;
    const double radius = 1.0 + 0.6 * u(rng);
    const bool coarse = trial % 2 == 0;
    hull::LabeledPolygon p;
    for (int i = 0; i < n; ++i) {
      const double a = 6.283185307179586 * (i + 0.4 * u(rng)) / n;
      Vec2 q(radius * std::cos(a), radius * std::sin(a));
      if (coarse) q = (q * 10.0).array().round().matrix() / 10.0;
      p.vertices.push_back(Vec2(toMm(q.x()) / 1000.0, toMm(q.y()) / 1000.0));
      p.labels.push_back(u(rng) < 0.7 ? S : O);
    }
    p.blocked.assign(p.size(), 0);
    const Vec2 v(0.1 * (u(rng) - 0.5), 0.1 * (u(rng) - 0.5));
    const Vec2 vp = coarse ? Vec2(0.0, 0.0) : Vec2(toMm(v.x()) / 1000.0, toMm(v.y()) / 1000.0);
    for (const Vec2& c : disc(vp, 2.2)) {
      const bool paper = paperLiteralCellCounts(p, vp, c);
      const bool ours = cellCounts(p, vp, c, config(CrossingRule::kNearest, {}, 2.2));
      ++compared;
      if (throughAVertex(p, vp, c)) {
        ++vertex_rays;
        differing += paper != ours ? 1 : 0;
        // The paper can only lose such a cell, never gain it.
        EXPECT_FALSE(paper && !ours) << "trial " << trial << " cell " << c.transpose();
      } else {
        ASSERT_EQ(paper, ours) << "trial " << trial << " cell " << c.transpose();
      }
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(vertex_rays, 20);
  EXPECT_GT(differing, 0);
}

}  // namespace
}  // namespace gg::gain::test
