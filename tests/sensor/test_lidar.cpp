#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/map/state_classifier.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/known_map.h"
#include "gg/world/world_builder.h"

namespace gg::sensor {
namespace {

const std::string kLane = std::string(GG_CONFIGS_DIR) + "/worlds/unit/obstacle_lane.yaml";

// Scans twice from each pose (DSVP's hit probability needs two hits for "occupied") and gives
// the robot perfect knowledge of the floor (z < 0), which a ground robot's terrain map provides.
void observe(const world::GroundTruth& truth, const std::vector<Vec3>& poses,
             map::OccupancyMap& m) {
  SimulatedLidar lidar(truth.grid(), LidarConfig());
  Scan scan;
  for (const Vec3& p : poses) {
    for (int i = 0; i < 2; ++i) {
      lidar.scan(p, 0.0, scan);
      m.insertScan(scan.points, scan.origin);
    }
  }
  Aabb floor = truth.bounds();
  floor.max.z() = 0.0;
  world::observeGroundTruth(truth, floor, m);
}

TEST(LidarConfigTest, DefaultsAreVlp16AndBadValuesAreRejected) {
  LidarConfig c;
  EXPECT_EQ(c.num_beams, 16);
  EXPECT_EQ(c.horizontal_samples, 360);
  EXPECT_DOUBLE_EQ(c.max_range, 15.0);
  c.max_range = -1.0;
  EXPECT_THROW(c.validate(), ConfigError);
  c = LidarConfig();
  c.vertical_min_deg = std::nan("");
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(LidarTest, DdaAgreesWithOctomapCastRay) {
  const world::GroundTruth truth = world::buildWorld(config::loadWorldSpec(kLane));
  const auto tree = truth.toOctree();
  SimulatedLidar lidar(truth.grid(), LidarConfig());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int agree = 0, total = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o(2.0 + 20.0 * (u(rng) + 1.0) / 2.0, 2.5 * u(rng), 0.75);
    const Vec3 d = Vec3(u(rng), u(rng), 0.3 * u(rng)).normalized();
    const double t = lidar.castRay(o, d);
    octomap::point3d end;
    const bool hit = tree->castRay(octomap::point3d(o.x(), o.y(), o.z()),
                                   octomap::point3d(d.x(), d.y(), d.z()), end, true, 15.0);
    ++total;
    if (!hit || t < 0.0) {
      agree += (hit == (t >= 0.0)) ? 1 : 0;
      continue;
    }
    const Vec3 p = o + (t + 1e-4) * d;
    agree += tree->coordToKey(p.x(), p.y(), p.z()) == tree->coordToKey(end) ? 1 : 0;
  }
  // Rays through a cell corner may pick either neighbour; anything else is a bug.
  EXPECT_GE(agree, total - 4) << agree << " of " << total;
}

// The ray walk (bricked cells, see SimulatedLidar) against an exact oracle: the smallest entry
// distance, over every non-free cell, of the ray into the cell's box. A grid whose sizes are not
// multiples of the brick edge, at an odd offset, with occupied and unknown cells.
TEST(LidarTest, RayWalkAgreesWithAnExactOracle) {
  world::DenseGrid grid(0.1, Vec3(-1.23, 0.4, 0.17), Vec3(1.17, 2.1, 1.27), CellState::kFree);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const world::Index3 dims = grid.dims();
  ASSERT_NE(dims.x() % 4, 0);
  for (int z = 0; z < dims.z(); ++z) {
    for (int y = 0; y < dims.y(); ++y) {
      for (int x = 0; x < dims.x(); ++x) {
        const double r = u(rng);
        if (r < 0.03) grid.set(world::Index3(x, y, z), CellState::kOccupied);
        if (r > 0.99) grid.set(world::Index3(x, y, z), CellState::kUnknown);
      }
    }
  }
  LidarConfig config;
  config.max_range = 1.5;
  const SimulatedLidar lidar(grid, config);
  const Aabb box = grid.bounds();
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o = box.min + (box.max - box.min).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const Vec3 d = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
    double best = std::numeric_limits<double>::infinity(), second = best;
    CellState best_state = CellState::kFree;
    for (int z = 0; z < dims.z(); ++z) {
      for (int y = 0; y < dims.y(); ++y) {
        for (int x = 0; x < dims.x(); ++x) {
          const world::Index3 l(x, y, z);
          if (grid.at(l) == CellState::kFree) continue;
          const Vec3 lo = grid.cellMin(l), hi = lo + Vec3::Constant(grid.resolution());
          double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
          for (int a = 0; a < 3; ++a) {
            double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
            if (ta > tb) std::swap(ta, tb);
            t_in = std::max(t_in, ta);
            t_out = std::min(t_out, tb);
          }
          if (t_in >= t_out || t_in > config.max_range) continue;
          if (t_in < best) {
            second = best;
            best = t_in;
            best_state = grid.at(l);
          } else {
            second = std::min(second, t_in);
          }
        }
      }
    }
    CellState state = CellState::kFree;
    const double t = lidar.castRay(o, d, &state);
    if (std::isinf(best)) {
      EXPECT_LT(t, 0.0) << "ray " << i;
      continue;
    }
    ++hits;
    ASSERT_GE(t, 0.0) << "ray " << i << " missed a cell at " << best;
    EXPECT_NEAR(t, best, 1e-9) << "ray " << i;
    if (second > best + 1e-9) {
      EXPECT_EQ(state, best_state) << "ray " << i;
    }
  }
  EXPECT_GT(hits, 900);
}

TEST(LidarTest, ScanIsDeterministicAndMissesLieBeyondMaxRange) {
  const world::GroundTruth truth = world::buildWorld(config::loadWorldSpec(kLane));
  SimulatedLidar lidar(truth.grid(), LidarConfig());
  Scan a, b;
  lidar.scan(Vec3(2.0, 0.0, 0.75), 0.3, a);
  lidar.scan(Vec3(2.0, 0.0, 0.75), 0.3, b, 4 * lidar.scanPeriod());
  EXPECT_DOUBLE_EQ(b.stamp_s, 0.8);  // the fifth scan at 5 Hz
  ASSERT_EQ(a.points.size(), 16u * 360u);
  EXPECT_EQ(a.points, b.points);
  EXPECT_GT(a.hits, 0u);
  EXPECT_LT(a.hits, a.points.size());  // the upward beams leave the lane (no ceiling)
  for (const Vec3& p : a.points) EXPECT_LE((p - a.origin).norm(), lidar.missDistance() + 1e-9);
}

TEST(LidarTest, RailingIsSeenThroughButNotPassable) {
  const world::GroundTruth truth = world::buildWorld(config::loadWorldSpec(kLane));
  map::OccupancyMap m{map::MapConfig()};
  observe(truth, {Vec3(2.0, 0.5, 0.75), Vec3(3.0, -0.5, 0.75)}, m);
  // Behind the railing, at the sensor's height, space is observed.
  EXPECT_EQ(m.cellState(Vec3(7.0, 0.45, 0.75)), CellState::kFree);
  EXPECT_EQ(m.cellState(Vec3(8.5, -0.45, 0.75)), CellState::kFree);
  // The rails themselves are seen as obstacles.
  EXPECT_EQ(m.cellState(Vec3(5.0, 0.45, 0.35)), CellState::kOccupied);
  map::StateClassifier classifier(m, map::RobotConfig());
  const map::MotionResult through =
      classifier.classifyMotion(Vec3(2.0, 0.45, 0.75), Vec3(7.0, 0.45, 0.75));
  EXPECT_EQ(through.state, map::StateClass::kOccupied);
  EXPECT_NEAR(through.failure_point.x(), 4.96 - 0.3, 0.35);
}

TEST(LidarTest, ShrubBlocksTheRobotNotTheSensor) {
  world::WorldSpec spec = config::loadWorldSpec(kLane);
  spec.railings.clear();
  const world::GroundTruth truth = world::buildWorld(spec);
  map::OccupancyMap m{map::MapConfig()};
  observe(truth, {Vec3(7.0, 0.0, 0.75), Vec3(8.0, 1.5, 0.75)}, m);
  EXPECT_EQ(m.cellState(Vec3(12.0, 0.0, 0.75)), CellState::kFree);  // seen over the shrubs
  map::StateClassifier classifier(m, map::RobotConfig());
  const map::MotionResult m1 =
      classifier.classifyMotion(Vec3(7.0, 0.0, 0.75), Vec3(12.0, 0.0, 0.75));
  EXPECT_EQ(m1.state, map::StateClass::kOccupied);
  EXPECT_LT(m1.failure_point.x(), 10.0);
}

TEST(LidarTest, UnobservedSpaceIsUnknownToTheClassifier) {
  const world::GroundTruth truth = world::buildWorld(config::loadWorldSpec(kLane));
  map::OccupancyMap m{map::MapConfig()};
  SimulatedLidar lidar(truth.grid(), LidarConfig());
  Scan scan;
  lidar.scan(Vec3(1.0, 0.0, 0.75), 0.0, scan);
  m.insertScan(scan.points, scan.origin);
  map::StateClassifier classifier(m, map::RobotConfig());
  // The floor just beside the robot is in the LiDAR's blind ring and never observed.
  EXPECT_EQ(classifier.classify(Vec3(2.0, 0.0, 0.75)).state, map::StateClass::kUnknown);
}

// Never-observed ground-truth cells: an opaque return under `occupied`, no return at all under
// `unobserved` (the robot learns nothing from what the map's maker never saw).
TEST(LidarUnknownCellsTest, UnknownCellsReturnOnlyWhenOpaque) {
  world::DenseGrid grid(0.1, Vec3(-5.0, -5.0, -1.0), Vec3(5.0, 5.0, 2.0), CellState::kFree);
  for (int i = 0; i < grid.dims().x(); ++i) {
    for (int j = 0; j < grid.dims().y(); ++j) {
      for (int k = 0; k < grid.dims().z(); ++k) {
        const Vec3 c = grid.cellCenter(world::Index3(i, j, k));
        if (c.x() > 3.0) grid.set(world::Index3(i, j, k), CellState::kUnknown);
      }
    }
  }
  const world::GroundTruth truth("unknown_wall", grid, Pose2{0.0, 0.0, 0.0}, 0.75);
  LidarConfig opaque;
  opaque.num_beams = 1;
  opaque.vertical_min_deg = opaque.vertical_max_deg = 0.0;
  opaque.horizontal_samples = 4;  // +x (the unknown wall), +y, -x, -y (misses)
  LidarConfig silent = opaque;
  silent.unknown_returns = false;
  Scan a, b;
  SimulatedLidar(grid, opaque).scan(Vec3(0.0, 0.0, 0.5), 0.0, a);
  SimulatedLidar(grid, silent).scan(Vec3(0.0, 0.0, 0.5), 0.0, b);
  EXPECT_EQ(a.points.size(), 4u);
  EXPECT_EQ(a.hits, 1u);
  EXPECT_EQ(b.points.size(), 3u);  // the ray into unknown space gives no point
  EXPECT_EQ(b.hits, 0u);
  world::GroundTruth scanned = truth;
  scanned.setUnknownCells(world::UnknownCells::kUnobserved);
  EXPECT_FALSE(lidarConfigFor(scanned).unknown_returns);
  EXPECT_TRUE(lidarConfigFor(truth).unknown_returns);
}

}  // namespace
}  // namespace gg::sensor
