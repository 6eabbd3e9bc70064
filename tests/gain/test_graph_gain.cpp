// Hand-checkable cases of Graph Gain: each test pins one rule of the definition in graph_gain.h.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "gain/graph_gain_cases.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/gain/graph_gain.h"

namespace gg::gain::test {
namespace {

TEST(GraphGainTest, AllPassableSquareCountsEveryOutsideCellInRange) {
  const Vec2 v(0.0, 0.0);
  std::int64_t expected = 0;
  for (const Vec2& c : disc(v, 2.0)) expected += (std::abs(c.x()) > 1 || std::abs(c.y()) > 1);
  EXPECT_EQ(columns(polygon(kSquare, {S, U, S, U}), v, config()), expected);
  EXPECT_GT(expected, 0);
}

TEST(GraphGainTest, FullyOccupiedSquareHasNoGain) {
  EXPECT_EQ(columns(polygon(kSquare, {O, O, O, O}), Vec2(0.0, 0.0), config()), 0);
}

TEST(GraphGainTest, OnlyTheWedgeBehindAPassableGapCounts) {
  // The right side has a gap from (1, -0.5) to (1, 0.5); everything else is occupied.
  const auto p =
      polygon({{-1, -1}, {1, -1}, {1, -0.5}, {1, 0.5}, {1, 1}, {-1, 1}}, {O, O, S, S, O, O});
  std::int64_t both = 0, one = 0;
  for (const Vec2& c : disc(Vec2::Zero(), 2.0)) {
    // The ray meets x = 1 at y = c.y / c.x (never exactly at a vertex on this grid, except on
    // the diagonals, where the corner (1, 1) ties with an occupied top edge).
    both += c.x() > 1 && std::abs(c.y()) < 0.5 * c.x();
    one += c.x() > 1 && std::abs(c.y()) < c.x();
  }
  EXPECT_EQ(columns(p, Vec2::Zero(), config()), both);
  EXPECT_EQ(columns(p, Vec2::Zero(), config(CrossingRule::kNearest, EdgePassability::kAtLeastOne)),
            one);
  EXPECT_LT(both, one);
}

TEST(GraphGainTest, CrossingRulesDisagreeBehindAnObstacle) {
  const Vec2 v(1.0, 1.5), c(7.1, 1.5);
  // nearest: the slit wall (occupied) is crossed first.
  EXPECT_FALSE(cellCounts(slitRoom(0), v, c, config(CrossingRule::kNearest, {}, 6.5)));
  // any: the right wall is passable.
  EXPECT_TRUE(cellCounts(slitRoom(0), v, c, config(CrossingRule::kAny, {}, 6.5)));
  // first_in_order: edge 1 (the right wall) comes first in this indexing ...
  EXPECT_TRUE(cellCounts(slitRoom(0), v, c, config(CrossingRule::kFirstInOrder, {}, 6.5)));
  // ... and the slit's left wall (then edge 0) comes first when the ring starts at (2.9, 0.5).
  EXPECT_FALSE(cellCounts(slitRoom(5), v, c, config(CrossingRule::kFirstInOrder, {}, 6.5)));
  // nearest and any do not depend on where the ring starts.
  for (std::size_t r = 0; r < 8; ++r) {
    EXPECT_FALSE(cellCounts(slitRoom(r), v, c, config(CrossingRule::kNearest, {}, 6.5)));
    EXPECT_TRUE(cellCounts(slitRoom(r), v, c, config(CrossingRule::kAny, {}, 6.5)));
  }
}

TEST(GraphGainTest, SegmentThroughAVertexNeedsEveryEdgeThroughItPassable) {
  // The ray from the centre to (1.1, 1.1) passes exactly through the corner (1, 1): the right
  // edge is passable, the top edge is not, so the cell is blocked under `nearest`.
  const std::vector<PointLabel> labels = {S, S, S, O};
  const Vec2 v(0.0, 0.0);
  EXPECT_FALSE(cellCounts(polygon(kSquare, labels), v, Vec2(1.1, 1.1), config()));
  EXPECT_TRUE(cellCounts(polygon(kSquare, labels), v, Vec2(1.1, 0.9), config()));
  EXPECT_TRUE(cellCounts(polygon(kSquare, labels), v, Vec2(1.1, 1.1), config(CrossingRule::kAny)));
  // Independent of the indexing: every rotation and the reversed ring give the same counts.
  const std::int64_t reference = columns(polygon(kSquare, labels), v, config());
  for (std::size_t r = 0; r < 4; ++r) {
    std::vector<Vec2> pv;
    std::vector<PointLabel> pl;
    for (std::size_t i = 0; i < 4; ++i) {
      pv.push_back(kSquare[(r + i) % 4]);
      pl.push_back(labels[(r + i) % 4]);
    }
    EXPECT_EQ(columns(polygon(pv, pl), v, config()), reference);
    std::vector<Vec2> rv(pv.rbegin(), pv.rend());
    std::vector<PointLabel> rl(pl.rbegin(), pl.rend());
    EXPECT_EQ(columns(polygon(rv, rl), v, config()), reference);
  }
}

TEST(GraphGainTest, ViewpointOnTheBoundaryExitsThroughItsOwnEdges) {
  // v is the corner (1, 1); cells straight outward meet no edge after v.
  const Vec2 v(1.0, 1.0), out(1.3, 1.3);
  EXPECT_TRUE(cellCounts(polygon(kSquare, {S, S, S, S}), v, out, config()));
  // One of the two edges through v blocked: the exit at v is blocked.
  EXPECT_FALSE(cellCounts(polygon(kSquare, {S, S, S, O}), v, out, config()));
  EXPECT_TRUE(cellCounts(polygon(kSquare, {S, S, S, O}), v, out,
                         config(CrossingRule::kNearest, EdgePassability::kAtLeastOne)));
  // Through the interior the far edge decides: from (1, 0) to (-1.3, 0.1) the left edge.
  // (v's own edge, the right one, meets S only at v and does not count.)
  EXPECT_TRUE(cellCounts(polygon(kSquare, {S, O, O, S}), Vec2(1.0, 0.0), Vec2(-1.3, 0.1),
                         config(CrossingRule::kNearest, {}, 2.5)));
  EXPECT_FALSE(cellCounts(polygon(kSquare, {O, S, S, O}), Vec2(1.0, 0.0), Vec2(-1.3, 0.1),
                          config(CrossingRule::kNearest, {}, 2.5)));
}

TEST(GraphGainTest, ViewpointOutsideSeesOutwardThroughItsNearestEdge) {
  // v = (1.5, 0) lies right of the square; its nearest edge is the right edge.
  const Vec2 v(1.5, 0.0);
  EXPECT_TRUE(cellCounts(polygon(kSquare, {O, S, S, O}), v, Vec2(2.1, 0.1), config()));
  EXPECT_FALSE(cellCounts(polygon(kSquare, {S, O, O, S}), v, Vec2(2.1, 0.1), config()));
  // Through the hull the first edge met (the right edge) decides.
  EXPECT_FALSE(cellCounts(polygon(kSquare, {S, O, O, S}), v, Vec2(-1.3, 0.1),
                          config(CrossingRule::kNearest, {}, 3.0)));
}

TEST(GraphGainTest, CollinearOverlapIsCrossedWhereItStarts) {
  // From (0, 0.1) the ray y = 0.1 meets the corner (1, 0.1), then runs along the edge
  // (2, 0.1)-(1, 0.1): both edges at the corner tie, so the vertical edge up to (1, 1) matters.
  const std::vector<Vec2> v = {{-1, -1}, {2, -1}, {2, 0.1}, {1, 0.1}, {1, 1}, {-1, 1}};
  const Vec2 vp(0.0, 0.1), c(2.3, 0.1);
  EXPECT_TRUE(
      cellCounts(polygon(v, {S, S, S, S, S, S}), vp, c, config(CrossingRule::kNearest, {}, 2.5)));
  EXPECT_FALSE(
      cellCounts(polygon(v, {S, S, S, S, O, S}), vp, c, config(CrossingRule::kNearest, {}, 2.5)));
}

TEST(GraphGainTest, DegenerateHullsBlockNothing) {
  const Vec2 v(0.3, 0.1);
  const auto all = static_cast<std::int64_t>(disc(v, 2.0).size());
  EXPECT_EQ(columns(polygon({}, {}), v, config()), all);
  EXPECT_EQ(columns(polygon({{0, 0}}, {O}), v, config()), all);
  EXPECT_EQ(columns(polygon({{0, 0}, {3, 0}}, {O, O}), v, config()), all);
}

TEST(GraphGainTest, VolumeUsesTheSlabLevelsCellAreaAndThreshold) {
  const auto p = polygon(kSquare, {S, S, S, S});
  GainConfig c = config();
  GraphGain g(c, 0.3);
  GainContext ctx;
  ctx.hull = &p;
  g.prepare(ctx);
  const std::int64_t cols = g.countColumns(Vec3(0, 0, 0.75));
  // z = 0.75: slab [0.35, 1.15) holds the 0.3 m level centres 0.45, 0.75, 1.05.
  const GainValue a = g.evaluate(Vec3(0, 0, 0.75));
  EXPECT_EQ(a.cells, 3 * cols);
  EXPECT_DOUBLE_EQ(a.volume_m3, static_cast<double>(3 * cols) * 0.2 * 0.2 * 0.3);
  // z = 0.6: slab [0.2, 1.0) holds 0.45 and 0.75 only.
  EXPECT_EQ(g.evaluate(Vec3(0, 0, 0.6)).cells, 2 * cols);
  // Below the minimum effective gain (in voxels of the map resolution) the gain is 0.
  c.min_effective_gain = static_cast<double>(3 * cols) * 0.2 * 0.2 / (0.3 * 0.3) + 1.0;
  GraphGain t(c, 0.3);
  t.prepare(ctx);
  EXPECT_EQ(t.evaluate(Vec3(0, 0, 0.75)).volume_m3, 0.0);
  EXPECT_EQ(t.evaluate(Vec3(0, 0, 0.75)).cells, 3 * cols);
}

TEST(GraphGainTest, WindowClipsCellsAndLevels) {
  const auto p = polygon(kSquare, {S, S, S, S});
  Aabb w;
  w.min = Vec3(0.0, -10, 0.5);
  w.max = Vec3(10, 10, 1.0);
  std::int64_t expected = 0;
  for (const Vec2& c : disc(Vec2::Zero(), 2.0)) {
    expected += c.x() >= 0.0 && (std::abs(c.x()) > 1 || std::abs(c.y()) > 1);
  }
  EXPECT_EQ(columns(p, Vec2::Zero(), config(), w), expected);
  GraphGain g(config(), 0.3);
  GainContext ctx;
  ctx.hull = &p;
  ctx.window = w;
  g.prepare(ctx);
  EXPECT_EQ(g.evaluate(Vec3(0, 0, 0.75)).cells, expected);  // only the level at 0.75
}

TEST(GraphGainTest, InvalidUseThrowsAndBadViewpointsHaveNoGain) {
  GainConfig c = config();
  c.cell_size_m = 0.25;
  EXPECT_NO_THROW(GraphGain(c, 0.3));
  c.cell_size_m = 0.2505;
  EXPECT_THROW(GraphGain(c, 0.3), ConfigError);
  c.cell_size_m = 0.0;
  EXPECT_THROW(GraphGain(c, 0.0005), ConfigError);  // a map resolution of 0.5 mm: odd mm
  GraphGain g(config(), 0.3);
  EXPECT_THROW(g.evaluate(Vec3::Zero()), std::logic_error);
  EXPECT_THROW(g.prepare(GainContext{}), std::invalid_argument);
  auto bad = polygon(kSquare, {S, S, S, S});
  bad.labels.pop_back();
  GainContext ctx;
  ctx.hull = &bad;
  EXPECT_THROW(g.prepare(ctx), std::invalid_argument);
  const auto p = polygon(kSquare, {S, S, S, S});
  ctx.hull = &p;
  g.prepare(ctx);
  EXPECT_EQ(g.evaluate(Vec3(NAN, 0, 0)), GainValue{});
  EXPECT_EQ(g.evaluate(Vec3(3e6, 0, 0)), GainValue{});
}

}  // namespace
}  // namespace gg::gain::test
