// Floor edges (floor_edges.h): the global stage's frontiers on the levels other than the
// robot's, on a hand-made map whose voxels are set one by one.
#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "gg/explore/floor_edges.h"
#include "gg/explore/frontiers.h"
#include "gg/map/occupancy_map.h"

namespace gg::explore {
namespace {

constexpr double kRes = 0.3;

// Voxel centre of index i on an axis (voxels [i res, (i + 1) res)).
double c(int i) { return (i + 0.5) * kRes; }

// A corridor 3 m wide (y voxels 0..9) between walls, floor at z = 0 (voxels k = -1 occupied),
// free above it up to 2.1 m. A platform from x = 3.0 to 4.5 m (x voxels 10..14) is solid up
// to 0.6 m (k = -1..1 occupied), its top seen (free above); beyond it (x voxels 15..19) the
// platform's height band k = 0..2 is unknown, the space above free: a platform (or a ramp)
// whose continuation the LiDAR passed over without a return.
struct PlatformMap {
  map::OccupancyMap map{[] {
    map::MapConfig m;
    m.resolution = kRes;
    return m;
  }()};
  PlatformMap() {
    std::vector<Vec3> occupied, free;
    for (int i = 0; i < 20; ++i) {
      for (int k = -1; k < 7; ++k) {
        occupied.push_back(Vec3(c(i), c(-1), c(k)));  // the walls
        occupied.push_back(Vec3(c(i), c(10), c(k)));
      }
      for (int j = 0; j < 10; ++j) {
        const bool platform = i >= 10 && i < 15;
        const bool beyond = i >= 15;
        for (int k = -1; k < 7; ++k) {
          const Vec3 p(c(i), c(j), c(k));
          if (k == -1 || (platform && k <= 1)) {
            occupied.push_back(p);
          } else if (!(beyond && k <= 2)) {
            free.push_back(p);
          }
        }
      }
    }
    map.setCells(occupied, CellState::kOccupied);
    map.setCells(free, CellState::kFree);
  }
};

FloorEdgeShape shape() { return FloorEdgeShape{0.75, 0.2, 0.6}; }

std::vector<Vec3> edgesOf(const map::OccupancyMap& m, double skip_ground) {
  std::vector<Vec3> out;
  findFloorEdges(m, Vec2(-1.0, -1.0), Vec2(7.0, 4.0), -1.0, 3.0, skip_ground, shape(),
                 [&](const Vec3& p) { out.push_back(p); });
  return out;
}

TEST(FloorEdges, TheObservedPlatformEndsWhereItsUnobservedContinuationBegins) {
  PlatformMap w;
  const std::vector<Vec3> edges = edgesOf(w.map, /*robot's ground=*/0.0);
  // One per corridor column of the platform's last observed voxel row, at the sensor height
  // over its top (0.6 m): none on the robot's floor, none at the platform's west side (a drop
  // to the floor, observed free), none on the walls' tops (no room beside them).
  ASSERT_EQ(edges.size(), 10u);
  std::set<int> ys;
  for (const Vec3& e : edges) {
    EXPECT_NEAR(e.x(), c(14), 1e-9);
    EXPECT_NEAR(e.z(), 0.6 + 0.75, 1e-9);
    ys.insert(static_cast<int>(std::floor(e.y() / kRes)));
    EXPECT_TRUE(isFloorEdge(w.map, e, shape()));
  }
  EXPECT_EQ(ys.size(), 10u);
  EXPECT_FALSE(isFloorEdge(w.map, Vec3(c(13), c(4), 1.35), shape()));  // the platform's inside
  EXPECT_FALSE(isFloorEdge(w.map, Vec3(c(5), c(4), 0.75), shape()));   // the floor, fully seen
}

TEST(FloorEdges, TheRobotsOwnLevelIsLeftToTheSensorHeightFrontiers) {
  PlatformMap w;
  // Standing on the platform: its edge is on the robot's level (within the step limit plus
  // half a voxel), so it is not searched; the floor below now is another level, and its one
  // edge is where the map ends, at the corridor's west end (x voxel 0).
  const std::vector<Vec3> from_platform = edgesOf(w.map, /*robot's ground=*/0.6);
  EXPECT_EQ(from_platform.size(), 10u);
  for (const Vec3& e : from_platform) {
    EXPECT_NEAR(e.x(), c(0), 1e-9);
    EXPECT_NEAR(e.z(), 0.75, 1e-9);
  }
  EXPECT_TRUE(edgesOf(w.map, 0.3).empty());  // both levels within the step limit
  EXPECT_EQ(edgesOf(w.map, 0.2).size(), 10u);
}

TEST(FloorEdges, TheKnownBoxHoldsEveryKnownVoxelAndFindsEdgesBeyondAWindow) {
  PlatformMap w;
  // Voxels known: x 0..19, y -1..10, z -1..6 (the walls' tops); faces included.
  const Aabb box = knownBox(w.map);
  const Aabb expected{Vec3(0.0, -kRes, -kRes), Vec3(20 * kRes, 11 * kRes, 7 * kRes)};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(box.min[a], expected.min[a], 1e-9) << a;
    EXPECT_NEAR(box.max[a], expected.max[a], 1e-9) << a;
  }
  // A robot 20 m away: its window (15 m each way) holds no edge; the known box holds all ten.
  std::size_t in_window = 0, in_box = 0;
  findFloorEdges(w.map, Vec2(-20.0 - 15.0, -15.0), Vec2(-20.0 + 15.0, 15.0), -5.0, 5.0, 0.0,
                 shape(), [&](const Vec3&) { ++in_window; });
  findFloorEdges(w.map, box.min.head<2>(), box.max.head<2>(), box.min.z(), box.max.z(), 0.0,
                 shape(), [&](const Vec3&) { ++in_box; });
  EXPECT_EQ(in_window, 0u);
  EXPECT_EQ(in_box, 10u);
  const map::OccupancyMap empty{map::MapConfig{}};
  EXPECT_EQ(knownBox(empty).volume(), 0.0);
}

TEST(FloorEdges, AnEdgeMovesOnAsTheContinuationIsSeen) {
  PlatformMap w;
  // The next row of the continuation is observed: its top at 0.6 m, free above.
  std::vector<Vec3> seen, above;
  for (int j = 0; j < 10; ++j) {
    for (int k = -1; k <= 1; ++k) seen.push_back(Vec3(c(15), c(j), c(k)));
    above.push_back(Vec3(c(15), c(j), c(2)));
  }
  w.map.setCells(seen, CellState::kOccupied);
  w.map.setCells(above, CellState::kFree);
  for (int j = 0; j < 10; ++j) {
    EXPECT_FALSE(isFloorEdge(w.map, Vec3(c(14), c(j), 1.35), shape()));
    EXPECT_TRUE(isFloorEdge(w.map, Vec3(c(15), c(j), 1.35), shape()));
  }
  // A continuation observed missing (free all the way down: a drop) is no edge.
  std::vector<Vec3> gone;
  for (int j = 0; j < 10; ++j) {
    for (int k = -1; k <= 2; ++k) gone.push_back(Vec3(c(16), c(j), c(k)));
  }
  w.map.setCells(gone, CellState::kFree);
  EXPECT_TRUE(edgesOf(w.map, 0.0).empty());
}

TEST(FloorEdges, FrontiersKeepOnePerLatticeCellAndCleanThemPerLevel) {
  PlatformMap w;
  Frontiers f(0.8, 3.0);
  const auto stands = [](const Vec3&) { return true; };
  f.addFloorEdges(w.map, Vec3(2.0, 1.5, 0.75), 0.0, Vec2(6.0, 6.0), 3.0, shape(), stands, 4);
  // The edge row at x = 4.35 m spans the lattice cells of y = 0, 0.8, 1.6, 2.4 and 3.2 m
  // (cells of 0.8 m centred on multiples of it) at x = 4.0 m.
  ASSERT_EQ(f.floorEdges(), 5u);
  EXPECT_EQ(f.size(), 5u);
  for (const Frontiers::Frontier& e : f.list()) {
    EXPECT_TRUE(e.floor_edge);
    EXPECT_EQ(e.iteration, 4);
  }
  // Where the robot cannot stand (the classifier's verdict), nothing is added.
  Frontiers none(0.8, 3.0);
  none.addFloorEdges(
      w.map, Vec3(2.0, 1.5, 0.75), 0.0, Vec2(6.0, 6.0), 3.0, shape(),
      [](const Vec3&) { return false; }, 4);
  EXPECT_EQ(none.size(), 0u);
  // Giving up the floor under a deck 3 m up gives up nothing on it, nor the other way round;
  // a clean on the platform's level does, for good.
  EXPECT_EQ(f.clean(Vec3(4.0, 1.5, 1.35 + 3.0)), 0u);
  EXPECT_EQ(f.clean(Vec3(4.0, 1.5, 1.35 - 2.0)), 0u);
  EXPECT_EQ(f.clean(Vec3(4.0, 1.5, 1.35)), 5u);
  f.addFloorEdges(w.map, Vec3(2.0, 1.5, 0.75), 0.0, Vec2(6.0, 6.0), 3.0, shape(), stands, 5);
  EXPECT_EQ(f.size(), 0u);
  // An update drops an edge that is no longer one.
  Frontiers g(0.8, 3.0);
  g.addFloorEdges(w.map, Vec3(2.0, 1.5, 0.75), 0.0, Vec2(6.0, 6.0), 3.0, shape(), stands, 4);
  std::vector<Vec3> seen;
  for (int j = 0; j < 10; ++j) {
    for (int k = -1; k <= 1; ++k) seen.push_back(Vec3(c(15), c(j), c(k)));
    for (int k = -1; k <= 2; ++k) seen.push_back(Vec3(c(16), c(j), c(k)));
  }
  w.map.setCells(seen, CellState::kOccupied);
  g.update(w.map, Vec3(2.0, 1.5, 0.75), Vec2(0.5, 0.5), 6);
  EXPECT_EQ(g.floorEdges(), 0u);
}

}  // namespace
}  // namespace gg::explore
