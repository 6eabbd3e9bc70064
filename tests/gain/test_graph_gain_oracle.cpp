// The production Graph Gain against the direct O(cells x edges) oracle: bit-identical gains on
// randomized polygons (simple, degenerate-prone and self-intersecting) and on real chi-shape
// hulls of RRT point sets in rooms and corridors, for every rule combination.
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <vector>

#include "gain/naive_graph_gain.h"
#include "gain/random_polygons.h"
#include "support/rrt_point_sets.h"
#include <gtest/gtest.h>

#include "gg/gain/graph_gain.h"
#include "gg/hull/hull_builder.h"

namespace gg::gain {
namespace {

struct Tally {
  int cases = 0;         // (polygon, rule combination) pairs
  int viewpoints = 0;    // evaluations compared
  int nonzero = 0;       // evaluations with a positive count
  int simple = 0;        // cases on a simple polygon
  int rule_changes = 0;  // viewpoints whose count differs between nearest and any
};

const CrossingRule kRules[] = {CrossingRule::kNearest, CrossingRule::kFirstInOrder,
                               CrossingRule::kAny};
const EdgePassability kPass[] = {EdgePassability::kBoth, EdgePassability::kAtLeastOne};

// Compares every rule combination on one polygon; returns false after the first mismatch.
bool compareAll(const hull::LabeledPolygon& p, const std::vector<Vec3>& viewpoints, GainConfig base,
                double map_res, const std::optional<Aabb>& window, Tally* tally) {
  std::vector<std::int64_t> nearest(viewpoints.size()), any(viewpoints.size());
  for (const CrossingRule rule : kRules) {
    for (const EdgePassability pass : kPass) {
      GainConfig c = base;
      c.crossing_rule = rule;
      c.edge_passability = pass;
      GraphGain fast(c, map_res);
      GainContext ctx;
      ctx.hull = &p;
      ctx.window = window;
      fast.prepare(ctx);
      ++tally->cases;
      tally->simple += fast.hullIsSimple() ? 1 : 0;
      for (std::size_t i = 0; i < viewpoints.size(); ++i) {
        const GainValue f = fast.evaluate(viewpoints[i]);
        const GainValue n = test::naiveGraphGain(p, viewpoints[i], c, map_res, window);
        ++tally->viewpoints;
        tally->nonzero += n.cells > 0 ? 1 : 0;
        if (pass == EdgePassability::kBoth && rule == CrossingRule::kNearest) nearest[i] = n.cells;
        if (pass == EdgePassability::kBoth && rule == CrossingRule::kAny) any[i] = n.cells;
        EXPECT_EQ(f.cells, n.cells)
            << "rule " << toString(rule) << ", " << toString(pass) << ", viewpoint "
            << viewpoints[i].transpose() << ", " << p.size() << " vertices";
        EXPECT_EQ(f.volume_m3, n.volume_m3);
        if (f != n) return false;
      }
    }
  }
  for (std::size_t i = 0; i < viewpoints.size(); ++i) {
    tally->rule_changes += nearest[i] != any[i] ? 1 : 0;
  }
  return true;
}

GainConfig randomBase(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GainConfig c;
  const double cells[] = {0.0, 0.2, 0.25, 0.3};
  c.cell_size_m = cells[rng() % 4];
  c.range_m = 1.5 + 2.5 * u(rng);
  c.min_effective_gain = u(rng) < 0.5 ? 0.0 : 10.0;
  return c;
}

TEST(GraphGainOracleTest, FastEqualsNaiveOnRandomPolygons) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally t;
  for (int shape = 0; shape < 200; ++shape) {
    hull::LabeledPolygon p;
    const Vec2 centre(10.0 * u(rng) - 5.0, 10.0 * u(rng) - 5.0);
    switch (shape % 5) {
      case 0:  // star, millimetre vertices
        p = test::starPolygon(rng, centre, 5 + static_cast<int>(rng() % 40), 0.5, 4.0, 0.001);
        break;
      case 1:  // star on a 0.15 m grid: cell centres of 0.3 m cells lie on it
        p = test::starPolygon(rng, centre, 5 + static_cast<int>(rng() % 30), 0.5, 4.0, 0.15);
        break;
      case 2:  // rectilinear, edges through cell centres
        p = test::skylinePolygon(rng, Vec2(-2.05, -1.05), 4 + static_cast<int>(rng() % 12), 0.3, 8);
        break;
      case 3:  // self-intersecting rings
        p = test::randomRing(rng, centre, 3 + static_cast<int>(rng() % 12), 3.0, 0.05);
        break;
      default:  // tiny or degenerate
        p = test::randomRing(rng, centre, static_cast<int>(rng() % 4), 2.0, 0.1);
        break;
    }
    const GainConfig base = randomBase(rng);
    const double map_res = rng() % 2 == 0 ? 0.3 : 0.2;
    std::vector<Vec3> vps = test::viewpointsFor(p, rng, 6, 0.3);
    if (vps.empty()) vps.emplace_back(centre.x(), centre.y(), 0.75);
    std::optional<Aabb> window;
    if (u(rng) < 0.3) {
      Aabb w;
      w.min = Vec3(centre.x() - 2.0, centre.y() - 3.0, 0.0);
      w.max = Vec3(centre.x() + 3.0, centre.y() + 2.0, 1.0);
      window = w;
    }
    ASSERT_TRUE(compareAll(p, vps, base, map_res, window, &t)) << "shape " << shape;
  }
  std::printf("random polygons: %d cases, %d viewpoints, %d non-zero, %d simple, %d rule changes\n",
              t.cases, t.viewpoints, t.nonzero, t.simple, t.rule_changes);
  EXPECT_GE(t.cases, 1000);
  // The cases are not vacuous: gains are found, both hull kinds occur, and the rules differ.
  EXPECT_GT(t.nonzero, t.viewpoints / 3);
  EXPECT_GT(t.simple, t.cases / 3);
  EXPECT_LT(t.simple, t.cases);
  EXPECT_GT(t.rule_changes, 20);
}

// A random known-column raster at `res` over the window, about `p_known` of it known.
KnownColumns randomKnown(std::mt19937& rng, const Aabb& window, double res, double p_known) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  KnownColumns k;
  k.resolution = res;
  k.i0 = static_cast<std::int64_t>(std::floor(window.min.x() / res)) - 1;
  k.j0 = static_cast<std::int64_t>(std::floor(window.min.y() / res)) - 1;
  k.width = static_cast<std::int64_t>(std::floor(window.max.x() / res)) - k.i0 + 2;
  k.height = static_cast<std::int64_t>(std::floor(window.max.y() / res)) - k.j0 + 2;
  for (std::int64_t n = 0; n < k.width * k.height; ++n) k.known.push_back(u(rng) < p_known);
  return k;
}

TEST(GraphGainOracleTest, KnownCellWeightAndPassableWindowEdgeEqualTheNaiveCount) {
  std::mt19937 rng(424242);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int compared = 0, differs_from_paper = 0, window_changes = 0;
  for (int shape = 0; shape < 120; ++shape) {
    const Vec2 centre(6.0 * u(rng) - 3.0, 6.0 * u(rng) - 3.0);
    hull::LabeledPolygon p =
        shape % 2 == 0
            ? test::starPolygon(rng, centre, 5 + static_cast<int>(rng() % 30), 0.5, 4.0, 0.001)
            : test::randomRing(rng, centre, 3 + static_cast<int>(rng() % 10), 3.0, 0.05);
    test::randomLabels(rng, &p, 0.5);
    const double map_res = rng() % 2 == 0 ? 0.3 : 0.2;
    GainConfig base = randomBase(rng);
    Aabb window;
    window.min = Vec3(centre.x() - 2.5 - u(rng), centre.y() - 2.5 - u(rng), 0.0);
    window.max = Vec3(centre.x() + 2.5 + u(rng), centre.y() + 2.5 + u(rng), 1.5);
    const KnownColumns known = randomKnown(rng, window, map_res, 0.2 + 0.6 * u(rng));
    std::vector<Vec3> vps = test::viewpointsFor(p, rng, 5, 0.3);
    vps.emplace_back(centre.x(), centre.y(), 0.75);
    for (const double weight : {1.0, 0.5, 0.25, 0.0}) {
      for (const bool beyond : {false, true}) {
        for (const CrossingRule rule : kRules) {
          GainConfig c = base;
          c.crossing_rule = rule;
          c.known_cell_weight = weight;
          c.beyond_window_passable = beyond;
          GraphGain fast(c, map_res);
          GainContext ctx;
          ctx.hull = &p;
          ctx.window = window;
          ctx.known = &known;
          fast.prepare(ctx);
          GainConfig paper = c;
          paper.known_cell_weight = 1.0;
          paper.beyond_window_passable = false;
          GainConfig paper_edge = c;
          paper_edge.beyond_window_passable = false;
          for (const Vec3& v : vps) {
            const GainValue f = fast.evaluate(v);
            const GainValue n = test::naiveGraphGain(p, v, c, map_res, window, &known);
            ASSERT_EQ(f, n) << "weight " << weight << ", beyond " << beyond << ", rule "
                            << toString(rule) << ", viewpoint " << v.transpose();
            ++compared;
            const GainValue lit = test::naiveGraphGain(p, v, paper, map_res, window, &known);
            differs_from_paper += lit != n ? 1 : 0;
            const GainValue e = test::naiveGraphGain(p, v, paper_edge, map_res, window, &known);
            window_changes += beyond && e != n ? 1 : 0;
          }
        }
      }
    }
  }
  std::printf("known cells: %d compared, %d differ from the paper, %d by the window's edge\n",
              compared, differs_from_paper, window_changes);
  // The settings change the gain often enough for the comparison to mean something.
  EXPECT_GT(differs_from_paper, compared / 4);
  EXPECT_GT(window_changes, 50);
}

TEST(GraphGainOracleTest, KnownCellsAreWorthTheirWeightInAHandCountedCase) {
  // An occupied square around the viewpoint with one passable side: the cells east of it in
  // range count. Half the window's columns are known (x < 2.4 m), so with weight 0 only the
  // cells east of x = 2.4 m count, and with weight 0.5 the known ones count half.
  hull::LabeledPolygon p;
  p.vertices = {Vec2(-1.2, -1.2), Vec2(1.2, -1.2), Vec2(1.2, 1.2), Vec2(-1.2, 1.2)};
  p.labels = {PointLabel::kOccupied, PointLabel::kSuccessful, PointLabel::kSuccessful,
              PointLabel::kOccupied};
  p.blocked = {0, 0, 0, 0};
  Aabb window;
  window.min = Vec3(-6.0, -6.0, 0.0);
  window.max = Vec3(6.0, 6.0, 1.5);
  KnownColumns known;
  known.resolution = 0.3;
  known.i0 = -20;
  known.j0 = -20;
  known.width = known.height = 40;
  for (std::int64_t j = 0; j < 40; ++j) {
    for (std::int64_t i = 0; i < 40; ++i) known.known.push_back(known.i0 + i < 8 ? 1 : 0);
  }
  GainConfig c;
  c.min_effective_gain = 0.0;
  GainContext ctx;
  ctx.hull = &p;
  ctx.window = window;
  ctx.known = &known;
  const Vec3 v(0.15, 0.15, 0.75);
  const auto columns = [&](double weight) {
    GainConfig w = c;
    w.known_cell_weight = weight;
    GraphGain g(w, 0.3);
    g.prepare(ctx);
    return g.countColumns(v);
  };
  // Cells (k + 1/2) 0.3 with centres east of the edge x = 1.2 (k >= 4) within 5 m of v whose
  // segment from v leaves through the inside of the east edge (|y| < 1.2 at x = 1.2; through a
  // corner the occupied neighbour ties and blocks). In units of 0.15 m, exactly: v = (1, 1), a
  // centre is (X, Y) = (2k + 1, 2j + 1), the edge is x = 8, and the crossing's y is
  // 1 + (Y - 1) 7 / (X - 1); 5 m is 33.3 units, so (X - 1)^2 + (Y - 1)^2 <= 1111.
  std::int64_t east_known = 0, east_unknown = 0;
  for (int k = 4; k < 20; ++k) {
    for (int j = -20; j < 20; ++j) {
      const int dx = 2 * k, dy = 2 * j;  // X - 1, Y - 1
      if (dx * dx + dy * dy > 1111) continue;
      if (std::abs(dx + 7 * dy) >= 8 * dx) continue;
      ++(k < 8 ? east_known : east_unknown);
    }
  }
  ASSERT_GT(east_known, 0);
  ASSERT_GT(east_unknown, 0);
  EXPECT_EQ(columns(1.0), east_known + east_unknown);
  EXPECT_EQ(columns(0.0), east_unknown);
  EXPECT_EQ(columns(0.5), std::llround(east_unknown + 0.5 * east_known));
  // Without the known columns the weight cannot be applied: a clear error, not a silent 1.
  GainConfig w = c;
  w.known_cell_weight = 0.0;
  GraphGain g(w, 0.3);
  GainContext no_known = ctx;
  no_known.known = nullptr;
  EXPECT_THROW(g.prepare(no_known), std::invalid_argument);
}

TEST(GraphGainOracleTest, FastEqualsNaiveOnChiShapeHullsOfRrtPointSets) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Tally t;
  for (int world = 0; world < 40; ++world) {
    const gg::test::RoomWorld w = gg::test::makeRoomWorld(rng, 2 + world % 2, 1 + world % 3);
    const double quantum = world % 4 == 0 ? 0.05 : 0.0;
    const ExplorationTree tree = gg::test::growRrt(w, 300 + 20 * (world % 5), rng, 1.0, quantum);
    hull::LabeledPolygon p = hull::buildHull(tree, hull::HullConfig());
    if (world % 3 == 0) test::randomLabels(rng, &p, 0.6);  // also random labels on real hulls
    // Viewpoints: tree nodes (inside, on or just outside the hull) and arbitrary points.
    std::vector<Vec3> vps;
    for (int k = 0; k < 4; ++k) vps.push_back(tree.nodes[rng() % tree.nodes.size()].position);
    for (const Vec3& q : test::viewpointsFor(p, rng, 3, 0.3)) vps.push_back(q);
    GainConfig base = randomBase(rng);
    base.range_m = 3.0 + 2.0 * u(rng);
    std::optional<Aabb> window;
    if (world % 2 == 0) {
      const Vec3 root = tree.nodes[0].position;
      Aabb a;
      a.min = root - Vec3(15, 15, 5);
      a.max = root + Vec3(15, 15, 5);
      window = a;
    }
    ASSERT_TRUE(compareAll(p, vps, base, 0.3, window, &t)) << "world " << world;
  }
  std::printf("chi-shape hulls: %d cases, %d viewpoints, %d non-zero, %d rule changes\n", t.cases,
              t.viewpoints, t.nonzero, t.rule_changes);
  EXPECT_GE(t.cases, 200);
  EXPECT_EQ(t.simple, t.cases);  // the chi-shape is always simple
  EXPECT_GT(t.nonzero, t.viewpoints / 3);
}

TEST(GraphGainOracleTest, FastEqualsNaiveWithoutRaster) {
  // A hull of 2 km spans more cells than the raster holds: the exact per-cell test is used.
  hull::LabeledPolygon p;
  p.vertices = {{-1000, -1000}, {1000, -1000}, {0.3, 0.2}, {-0.4, 1000}};
  p.labels = {PointLabel::kSuccessful, PointLabel::kOccupied, PointLabel::kUnknown,
              PointLabel::kSuccessful};
  p.blocked = {0, 0, 0, 0};
  Tally t;
  std::mt19937 rng(5);
  GainConfig base;
  base.range_m = 3.0;
  base.cell_size_m = 0.2;
  base.min_effective_gain = 0.0;
  std::vector<Vec3> vps = {{0.0, 0.0, 0.75}, {0.3, 0.2, 0.75}, {0.5, 0.5, 0.75}, {-1, -2, 0.7}};
  ASSERT_TRUE(compareAll(p, vps, base, 0.3, std::nullopt, &t));
  EXPECT_GT(t.nonzero, 0);
}

}  // namespace
}  // namespace gg::gain
