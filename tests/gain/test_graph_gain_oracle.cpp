// The production Graph Gain against the direct O(cells x edges) oracle: bit-identical gains on
// randomized polygons (simple, degenerate-prone and self-intersecting) and on real chi-shape
// hulls of RRT point sets in rooms and corridors, for every rule combination.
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
