// Terrain evidence: the rays' exact heights at 0.1 m cells, and the classifier's drop rule that
// reads them, on a world whose floor lies at an odd height and whose pit rim lies inside a voxel.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_footprint.h"
#include "gg/map/state_classifier.h"
#include "gg/map/terrain_evidence.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/body_check.h"

namespace gg::map {
namespace {

TEST(TerrainEvidenceTest, ARayLeavesItsExitHeightOverEachCellAndItsReturnInTheLast) {
  TerrainEvidence e(0.1);
  std::vector<TerrainEvidence::Index> changed;
  // From (0.05, 0.05) at 1 m down to (1.05, 0.05) at 0 m: the height falls 1 m per metre, so
  // over cell i (x in [0.1 i, 0.1 i + 0.1]) the ray is lowest where it leaves, at x = 0.1 i + 0.1.
  e.insertRay(Vec3(0.05, 0.05, 1.0), Vec3(1.05, 0.05, 0.0), /*hit=*/true, 0.01, changed);
  for (int i = 0; i < 10; ++i) {
    EXPECT_NEAR(e.at(i, 0).pass_min, 1.0 - (0.1 * i + 0.1 - 0.05), 1e-6) << i;
    EXPECT_TRUE(std::isinf(e.at(i, 0).hit_min)) << i;
  }
  // The return's cell holds the return, and no pass: the ray stopped on a surface there.
  EXPECT_NEAR(e.at(10, 0).hit_min, 0.0, 1e-6);
  EXPECT_TRUE(std::isinf(e.at(10, 0).pass_min));
  EXPECT_EQ(changed.size(), 11U);
  // A lower pass replaces a higher one; a higher one changes nothing.
  changed.clear();
  e.insertRay(Vec3(0.05, 0.05, 2.0), Vec3(1.05, 0.05, 1.0), true, 0.01, changed);
  EXPECT_NEAR(e.at(3, 0).pass_min, 0.65, 1e-6);
  EXPECT_TRUE(changed.empty());
  // A miss passes over its last cell; a rising ray is not recorded.
  e.insertRay(Vec3(-0.05, -0.05, 1.0), Vec3(-0.35, -0.05, 0.4), /*hit=*/false, 0.01, changed);
  EXPECT_NEAR(e.at(-4, -1).pass_min, 0.4, 1e-6);
  EXPECT_NEAR(e.at(-1, -1).pass_min, 0.9, 1e-6);
  e.insertRay(Vec3(0.05, 2.05, 1.0), Vec3(0.05, 3.05, 1.5), true, 0.01, changed);
  EXPECT_TRUE(std::isinf(e.at(0, 25).pass_min));
  EXPECT_TRUE(std::isinf(e.at(0, 30).hit_min));
  // The tiles' bound: nothing in a box lies below its lowest pass.
  EXPECT_NEAR(e.lowestPass(Vec2(0.0, 0.0), Vec2(1.0, 0.5)), 0.05, 1e-6);
  EXPECT_TRUE(std::isinf(e.lowestPass(Vec2(50.0, 50.0), Vec2(51.0, 51.0))));
}

// The robot drives towards x = 5.0 on a floor at 0.17 m, scanning every 0.1 m, in one of the unit
// worlds with something at x = 5.0 (a pit's rim, a platform's edge).
struct Approach {
  explicit Approach(const std::string& world)
      : truth(config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/unit/" + world)) {}
  world::GroundTruth truth;
  RobotConfig robot = [] {
    RobotConfig r;
    r.unobserved_floor = RobotConfig::UnobservedFloor::kAssumeLevel;
    return r;
  }();

  OccupancyMap drive(double terrain_resolution) const {
    MapConfig config;
    config.keep_occupied = true;
    config.terrain_resolution = terrain_resolution;
    OccupancyMap map(config);
    const sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    sensor::Scan scan;
    for (int i = 0; i <= 30; ++i) {
      const Vec3 sensor = standingSensorPosition(map, robot, 1.0 + 0.1 * i, 0.3, 0.17);
      lidar.scan(sensor, 0.0, scan);
      map.insertScan(scan.points, scan.origin);
      insertRobotFootprint(map, robot, sensor);
    }
    return map;
  }
};

TEST(DropEvidenceTest, TheRaysFindThePitRimThatTheVoxelsHide) {
  const Approach world("odd_floor_pit.yaml");
  const OccupancyMap with = world.drive(0.1), without = world.drive(0.0);
  const StateClassifier classify_with(with, world.robot), classify_without(without, world.robot);
  const double ground = with.groundLevel(0.17);  // 0.3: the voxel [0, 0.3) holds the floor
  ASSERT_NEAR(ground, 0.3, 1e-9);
  const world::BodyCheck truth(world.truth.grid(), world.robot, world.truth.unknownCells());
  const double r = world.robot.radius;

  // The disc 8 cm over the rim: the ground truth refuses it, the voxels alone accept it (the
  // voxel [4.8, 5.1) holds floor), the terrain evidence finds the drop.
  for (const double y : {-1.0, 0.3, 1.5}) {
    const double x = 5.0 - r + 0.08;
    std::string why;
    EXPECT_TRUE(std::isnan(truth.groundAt(x, y, 0.17, &why))) << y;
    EXPECT_EQ(classify_without.classifyAt(x, y, ground).state, StateClass::kFree) << y;
    const StateResult s = classify_with.classifyAt(x, y, ground);
    EXPECT_EQ(s.state, StateClass::kOccupied) << y;
    EXPECT_EQ(s.reason, StateReason::kDrop) << y;
  }
  // The clearance: a state keeps drop_clearance (0.3 m) beyond its footprint from the evidence,
  // so the robot stops short of the rim, and is free where it may stand.
  const double clear = with.config().drop_clearance;
  for (const double y : {-1.0, 0.3, 1.5}) {
    EXPECT_EQ(classify_with.classifyAt(5.0 - r - clear - 0.15, y, ground).state, StateClass::kFree)
        << y;
  }
  // On the odd floor away from the pit the evidence changes nothing: every state the voxels
  // call free on the approach is free with it too (rays pass over that floor, never below it).
  int compared = 0;
  for (double x = 0.5; x <= 5.0 - r - clear - 0.15; x += 0.05) {
    for (double y = -2.5; y <= 2.5; y += 0.25) {
      const StateResult a = classify_without.classifyAt(x, y, ground);
      if (a.state != StateClass::kFree) continue;
      ++compared;
      EXPECT_EQ(classify_with.classifyAt(x, y, ground).state, StateClass::kFree) << x << " " << y;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(DropEvidenceTest, TheReturnsShowAPlatformThatTheVoxelsTakeForAStep) {
  const Approach world("odd_floor_platform.yaml");
  const OccupancyMap with = world.drive(0.1), without = world.drive(0.0);
  const StateClassifier classify_with(with, world.robot), classify_without(without, world.robot);
  const world::BodyCheck truth(world.truth.grid(), world.robot, world.truth.unknownCells());
  const double sensor_z = with.groundLevel(0.17) + world.robot.sensor_height;
  for (const double y : {-1.0, 0.3, 1.5}) {
    // Onto the 0.4 m platform: the ground truth refuses it (twice the step limit), the voxels
    // show a 0.3 m step and accept the motion, the returns' exact heights refuse it.
    EXPECT_TRUE(std::isnan(truth.groundAt(6.0, y, 0.17))) << y;
    const Vec3 from(4.0, y, sensor_z), to(6.0, y, sensor_z);
    EXPECT_EQ(classify_without.classifyMotion(from, to).state, StateClass::kFree) << y;
    const MotionResult m = classify_with.classifyMotion(from, to);
    EXPECT_EQ(m.state, StateClass::kOccupied) << y;
    // The first refused sample straddles the edge: a 0.4 m spread of the exact heights.
    const StateResult s = classify_with.classify(m.failure_point);
    EXPECT_EQ(s.reason, StateReason::kRoughTerrain) << y << ": " << describe(s, world.robot);
    EXPECT_NEAR(s.step_m, 0.4, 0.02) << y;
  }
  // On the floor the evidence changes nothing.
  int compared = 0;
  for (double x = 0.5; x <= 5.0 - world.robot.radius - 0.05; x += 0.05) {
    for (double y = -2.5; y <= 2.5; y += 0.25) {
      const Vec3 p(x, y, sensor_z);
      if (classify_without.classify(p).state != StateClass::kFree) continue;
      ++compared;
      const StateResult r = classify_with.classify(p);
      EXPECT_EQ(r.state, StateClass::kFree) << x << " " << y << ": " << describe(r, world.robot);
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(DropEvidenceTest, AMapWithoutEvidenceOrReadFromAFileHasNoVerdict) {
  MapConfig config;
  EXPECT_EQ(OccupancyMap(config).terrain(), nullptr);
  config.terrain_resolution = 0.1;
  const OccupancyMap map(config);
  ASSERT_NE(map.terrain(), nullptr);
  EXPECT_TRUE(map.terrain()->empty());
  config.terrain_resolution = -0.1;
  EXPECT_THROW(config.validate(), ConfigError);
  config.terrain_resolution = 0.1;
  config.drop_clearance = std::nan("");
  EXPECT_THROW(config.validate(), ConfigError);
}

}  // namespace
}  // namespace gg::map
