// DSVP's Unknown Gain on small hand-built maps, and against a literal per-voxel reference.
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "support/map_builders.h"
#include <gtest/gtest.h>

#include "gg/gain/unknown_gain.h"

namespace gg::gain {
namespace {

GainConfig config(bool bug = false) {
  GainConfig c;
  c.method = GainMethod::kUnknown;
  c.min_effective_gain = 0.0;
  c.reproduce_dsvp_fov_bug = bug;
  return c;
}

GainValue evaluate(const map::OccupancyMap& m, const Vec3& v, const GainConfig& c,
                   const std::optional<Aabb>& window = std::nullopt) {
  UnknownGain g(m, c);
  GainContext ctx;
  ctx.window = window;
  g.prepare(ctx);
  return g.evaluate(v);
}

// The candidates of the definition, enumerated directly (0.3 m map).
std::int64_t candidates(const Vec3& v, bool bug, const std::optional<Aabb>& window) {
  const double r = 0.3, tan_half = std::tan(15.0 * M_PI / 180.0);
  std::int64_t n = 0;
  for (int i = -40; i < 40; ++i) {
    for (int j = -40; j < 40; ++j) {
      for (int k = -10; k < 10; ++k) {
        const Vec3 c((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r);
        const Vec3 d = c - v;
        if (d.squaredNorm() > 25.0 || c.z() < v.z() - 0.4 || c.z() >= v.z() + 0.4) continue;
        const double cone = d.head<2>().norm() * tan_half;
        if (bug ? !(d.z() < cone) : !(std::abs(d.z()) < cone)) continue;
        if (window &&
            ((c.array() < window->min.array()).any() || (c.array() >= window->max.array()).any())) {
          continue;
        }
        ++n;
      }
    }
  }
  return n;
}

TEST(UnknownGainTest, EmptyMapCountsEveryCandidateVoxel) {
  map::OccupancyMap m{map::MapConfig()};
  const Vec3 v(0.1, -0.2, 0.75);
  const GainValue g = evaluate(m, v, config());
  EXPECT_EQ(g.cells, candidates(v, false, std::nullopt));
  EXPECT_DOUBLE_EQ(g.volume_m3, static_cast<double>(g.cells) * 0.3 * 0.3 * 0.3);
  // DSVP's bracket bug accepts every voxel below the viewpoint: more voxels.
  const GainValue b = evaluate(m, v, config(true));
  EXPECT_EQ(b.cells, candidates(v, true, std::nullopt));
  EXPECT_GT(b.cells, g.cells);
}

TEST(UnknownGainTest, WindowClipsCandidates) {
  map::OccupancyMap m{map::MapConfig()};
  const Vec3 v(0.1, -0.2, 0.75);
  Aabb w;
  w.min = Vec3(0.1, -10.0, 0.5);
  w.max = Vec3(10.0, 1.0, 1.0);
  EXPECT_EQ(evaluate(m, v, config(), w).cells, candidates(v, false, w));
}

// A free 12 x 12 x 3 m block with the voxels at `unknown` deleted and those at `occupied` set.
map::OccupancyMap block(const std::vector<Vec3>& unknown, const std::vector<Vec3>& occupied) {
  map::OccupancyMap m{map::MapConfig()};
  test::fillBox(m, Vec3(-6, -6, -0.6), Vec3(6, 6, 2.4), CellState::kFree);
  m.setCells(unknown, CellState::kUnknown);
  m.setCells(occupied, CellState::kOccupied);
  return m;
}

TEST(UnknownGainTest, VerticalFieldOfViewIsTestedCorrectly) {
  const Vec3 v(0.15, 0.15, 0.75);  // a voxel centre
  // One level above at 0.45 m horizontally: above the 15 degree cone (0.12 m), never counted.
  const Vec3 above(0.6, 0.15, 1.05), below(0.6, 0.15, 0.45), far_above(3.15, 0.15, 1.05);
  EXPECT_EQ(evaluate(block({above}, {}), v, config()).cells, 0);
  EXPECT_EQ(evaluate(block({above}, {}), v, config(true)).cells, 0);
  // One level below: outside the cone, but DSVP's bug accepts everything below.
  EXPECT_EQ(evaluate(block({below}, {}), v, config()).cells, 0);
  EXPECT_EQ(evaluate(block({below}, {}), v, config(true)).cells, 1);
  // 3 m away one level up is inside the cone (0.8 m) for both.
  EXPECT_EQ(evaluate(block({far_above}, {}), v, config()).cells, 1);
}

TEST(UnknownGainTest, OccupiedVoxelsBlockUnknownOnesDoNot) {
  const Vec3 v(0.15, 0.15, 0.75), target(3.15, 0.15, 0.75), between(1.65, 0.15, 0.75);
  EXPECT_EQ(evaluate(block({target}, {}), v, config()).cells, 1);
  EXPECT_EQ(evaluate(block({target}, {between}), v, config()).cells, 0);
  // An unknown voxel in between is itself counted and does not hide the target.
  EXPECT_EQ(evaluate(block({target, between}, {}), v, config()).cells, 2);
  // An occupied target is not unknown: nothing counts.
  EXPECT_EQ(evaluate(block({}, {target}), v, config()).cells, 0);
}

TEST(UnknownGainTest, MinimumEffectiveGainZeroesSmallCounts) {
  const Vec3 v(0.15, 0.15, 0.75);
  GainConfig c = config();
  c.min_effective_gain = 3.0;
  const GainValue g = evaluate(block({{3.15, 0.15, 0.75}, {0.15, 3.15, 0.75}}, {}), v, c);
  EXPECT_EQ(g.cells, 2);
  EXPECT_EQ(g.volume_m3, 0.0);
}

// DSVP's gain() written literally: every candidate looked up with search(), a fresh KeyRay per
// voxel. The evaluator's dense cache must give the same counts.
std::int64_t literal(const map::OccupancyMap& m, const Vec3& v) {
  const octomap::OcTree& t = *m.octree();
  const double r = t.getResolution(), tan_half = std::tan(15.0 * M_PI / 180.0);
  std::int64_t n = 0;
  for (int i = -40; i < 40; ++i) {
    for (int j = -40; j < 40; ++j) {
      for (int k = -10; k < 10; ++k) {
        const Vec3 c((i + 0.5) * r, (j + 0.5) * r, (k + 0.5) * r);
        const Vec3 d = c - v;
        if (d.squaredNorm() > 25.0 || c.z() < v.z() - 0.4 || c.z() >= v.z() + 0.4) continue;
        if (!(std::abs(d.z()) < d.head<2>().norm() * tan_half)) continue;
        if (m.cellState(c) != CellState::kUnknown) continue;
        octomap::KeyRay ray;
        const octomap::point3d o(v.x(), v.y(), v.z()), e(c.x(), c.y(), c.z());
        t.computeRayKeys(o, e, ray);
        const octomap::OcTreeKey target = t.coordToKey(e);
        bool visible = true;
        for (const auto& key : ray)
          visible &= key == target || m.cellState(key) != CellState::kOccupied;
        n += visible ? 1 : 0;
      }
    }
  }
  return n;
}

TEST(UnknownGainTest, MatchesALiteralImplementationOnAScannedMap) {
  // A room scanned from two positions: free space carved, walls occupied, the rest unknown.
  map::OccupancyMap m{map::MapConfig()};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> a(0.0, 2.0 * M_PI), z(-0.5, 2.0);
  for (const Vec3& origin : {Vec3(0.2, 0.1, 0.75), Vec3(1.3, -0.4, 0.75)}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < 3000; ++i) {
      const double t = a(rng);
      // Walls of a 7 x 5 m box, with a doorway on the east side the scan passes through.
      const Vec2 d(std::cos(t), std::sin(t));
      const double sx = d.x() > 0 ? (3.5 - origin.x()) / d.x() : (-3.5 - origin.x()) / d.x();
      const double sy = d.y() > 0 ? (2.5 - origin.y()) / d.y() : (-2.5 - origin.y()) / d.y();
      double s = std::min(sx, sy);
      const Vec2 hit = origin.head<2>() + s * d;
      if (sx < sy && hit.x() > 0 && std::abs(hit.y()) < 0.6) s += 20.0;  // doorway: a miss
      const Vec2 p = origin.head<2>() + s * d;
      pts.emplace_back(p.x(), p.y(), z(rng));
    }
    m.insertScan(pts, origin);
    m.insertScan(pts, origin);
  }
  for (const Vec3& v : {Vec3(0.2, 0.1, 0.75), Vec3(2.9, 0.05, 0.6), Vec3(-1.0, 1.5, 0.9)}) {
    const GainValue g = evaluate(m, v, config());
    EXPECT_EQ(g.cells, literal(m, v)) << v.transpose();
    EXPECT_GT(g.cells, 0);
  }
}

}  // namespace
}  // namespace gg::gain
