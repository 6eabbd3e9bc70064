// The exact footprint (MapConfig::exact_footprint): standard 0.9 m doors at the 0.3 m map, on a
// floor at an odd height, never a state the ground truth refuses.
#include <cmath>
#include <string>
#include <vector>

#include "map/approach.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_footprint.h"
#include "gg/map/state_classifier.h"
#include "gg/map/terrain_evidence.h"
#include "gg/world/body_check.h"

namespace gg::map {
namespace {

MapConfig explorationLike(bool exact) {
  MapConfig c;
  c.keep_occupied = true;
  c.terrain_resolution = 0.1;
  c.exact_footprint = exact;
  return c;
}

// Along the wall 1.5 m in front of it (x = 3.5): the robot has seen the doors, not passed them.
const std::vector<Vec2> kApproach{Vec2(2.0, 0.0), Vec2(3.5, 0.0), Vec2(3.5, -3.5), Vec2(3.5, 3.5)};
// Then through the door, north behind the wall and back through the corner door.
const std::vector<Vec2> kThrough{Vec2(2.0, 0.0),   Vec2(3.5, 0.0),  Vec2(3.5, -1.75),
                                 Vec2(6.5, -1.75), Vec2(6.5, 3.55), Vec2(3.5, 3.55)};

TEST(ExactFootprintTest, NeedsTerrainEvidence) {
  MapConfig c;
  c.exact_footprint = true;
  try {
    c.validate();
    FAIL() << "accepted exact_footprint without terrain evidence";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("exact_footprint"), std::string::npos) << e.what();
  }
  c.terrain_resolution = 0.1;
  EXPECT_NO_THROW(c.validate());
}

TEST(ExactFootprintTest, TheCoreIsHalfAVoxelSmaller) {
  RobotConfig robot;
  const RobotConfig core = voxelCore(robot, explorationLike(true));
  EXPECT_DOUBLE_EQ(core.radius, 0.15);
  EXPECT_DOUBLE_EQ(core.length, 0.3);
  EXPECT_EQ(voxelCore(robot, explorationLike(false)), robot);
}

// A return on a cell face belongs to the cell behind the face along the ray, whichever way float
// rounding takes the point: the free cell in front of a wall holds no return of it.
TEST(ExactFootprintTest, AReturnOnACellFaceBelongsToTheCellBehindIt) {
  TerrainEvidence e(0.1);
  std::vector<TerrainEvidence::Index> changed;
  // The face x = 0.3 (between cells 2 and 3), from the west and from the east, a hair off.
  for (const double face : {0.3, std::nextafter(0.3, 0.0), std::nextafter(0.3, 1.0)}) {
    TerrainEvidence from_west(0.1), from_east(0.1);
    from_west.insertRay(Vec3(-1.05, 0.05, 0.75), Vec3(face, 0.05, 0.4), true, 0.0, changed);
    from_east.insertRay(Vec3(1.55, 0.05, 0.75), Vec3(face, 0.05, 0.4), true, 0.0, changed);
    EXPECT_NEAR(from_west.at(3, 0).hit_min, 0.4, 1e-6) << face;
    EXPECT_TRUE(std::isinf(from_west.at(2, 0).hit_min)) << face;
    EXPECT_NEAR(from_east.at(2, 0).hit_min, 0.4, 1e-6) << face;
    EXPECT_TRUE(std::isinf(from_east.at(3, 0).hit_min)) << face;
  }
  // A vertical return stays in its cell.
  e.insertRay(Vec3(0.55, 0.55, 0.75), Vec3(0.55, 0.55, 0.0), true, 0.0, changed);
  EXPECT_NEAR(e.at(5, 5).hit_min, 0.0, 1e-6);
}

// The robot's own body passes over every cell its disc overlaps, and only those.
TEST(ExactFootprintTest, TheRobotsBodyPassesOverTheCellsItOverlaps) {
  OccupancyMap map(explorationLike(true));
  const RobotConfig robot;
  // Standing at (1.0, 1.0): the disc of 0.3 m overlaps the cells up to x = 1.3 exclusive.
  insertRobotFootprint(map, robot, Vec3(1.0, 1.0, 0.75));
  const TerrainEvidence& e = *map.terrain();
  EXPECT_NEAR(e.at(10, 10).pass_min, 0.2, 1e-6);   // ground 0 + clearance 0.2
  EXPECT_NEAR(e.at(7, 10).pass_min, 0.2, 1e-6);    // [0.7, 0.8): overlapped
  EXPECT_TRUE(std::isinf(e.at(6, 10).pass_min));   // [0.6, 0.7): beyond the disc
  EXPECT_TRUE(std::isinf(e.at(13, 10).pass_min));  // [1.3, 1.4): only touched
  EXPECT_NEAR(e.at(12, 12).pass_min, 0.2, 1e-6);   // the corner cell (1.2, 1.2) is overlapped
  EXPECT_TRUE(std::isinf(e.at(13, 12).pass_min));
  // A pass counts as a change of the map there, for remembered motions.
  EXPECT_GT(map.lastChange(Vec2(0.9, 0.9), Vec2(1.1, 1.1)), 0u);
  // Without the exact footprint the robot writes no evidence.
  OccupancyMap voxels(explorationLike(false));
  insertRobotFootprint(voxels, robot, Vec3(1.0, 1.0, 0.75));
  EXPECT_TRUE(voxels.terrain()->empty());
}

TEST(ExactFootprintTest, StandardDoorsPassAtTheDefaultMap) {
  const Approach world("narrow_doors.yaml");
  const OccupancyMap exact = world.driveWith(explorationLike(true), kApproach);
  const OccupancyMap voxels = world.driveWith(explorationLike(false), kApproach);
  const StateClassifier with(exact, world.robot), without(voxels, world.robot);
  const double z = exact.groundLevel(0.17) + world.robot.sensor_height;
  // Straight through each door along its centre line, from 1.5 m in front to 1.5 m behind.
  for (const double y : {-1.75, 3.55}) {
    const MotionResult m = with.classifyMotion(Vec3(3.5, y, z), Vec3(6.5, y, z));
    EXPECT_NE(m.state, StateClass::kOccupied)
        << "door at y " << y << ": " << describe(with.classify(m.failure_point), world.robot);
    EXPECT_GT(m.last_valid_fraction, 0.9) << y;
    // The voxels alone close both doors to the 0.6 m body.
    EXPECT_EQ(without.classifyMotion(Vec3(3.5, y, z), Vec3(6.5, y, z)).state, StateClass::kOccupied)
        << y;
  }
  // The 0.5 m gap stays shut.
  EXPECT_EQ(with.classifyMotion(Vec3(3.5, 0.85, z), Vec3(6.5, 0.85, z)).state,
            StateClass::kOccupied);
}

// Every state the classifier calls free is one the ground truth accepts, on a map from the
// approach and one from the drive through the doors; and some states in each door are free.
TEST(ExactFootprintTest, NoStateTheGroundTruthRefusesIsFree) {
  const Approach world("narrow_doors.yaml");
  const world::BodyCheck truth(world.truth.grid(), world.robot, world.truth.unknownCells());
  for (const auto* path : {&kApproach, &kThrough}) {
    const OccupancyMap map = world.driveWith(explorationLike(true), *path);
    const StateClassifier classify(map, world.robot);
    const double ground = map.groundLevel(0.17);
    int free_in_door = 0, free_in_corner_door = 0, refused_by_truth = 0;
    for (double x = 4.0; x <= 6.0; x += 0.02) {
      for (double y = -3.9; y <= 4.0; y += 0.02) {
        world::Refusal why;
        const bool accepted = !std::isnan(truth.groundAt(x, y, 0.17, &why));
        const StateResult s = classify.classifyAt(x, y, ground);
        if (!accepted) ++refused_by_truth;
        if (s.state != StateClass::kFree) continue;
        EXPECT_TRUE(accepted) << "free at (" << x << ", " << y << ") but " << why.text;
        if (std::abs(x - 5.0) < 0.1 && y > -2.2 && y < -1.3) ++free_in_door;
        if (std::abs(x - 5.0) < 0.1 && y > 3.1) ++free_in_corner_door;
        // Nothing in the 0.5 m gap.
        EXPECT_FALSE(std::abs(x - 5.0) < 0.1 && y > 0.6 && y < 1.1) << x << " " << y;
      }
    }
    EXPECT_GT(refused_by_truth, 5000);
    EXPECT_GT(free_in_door, 0);
    EXPECT_GT(free_in_corner_door, 0);
  }
}

// The motion checks with the fast paths give what the per-sample reference gives.
TEST(ExactFootprintTest, FastMotionChecksMatchTheReference) {
  const Approach world("narrow_doors.yaml");
  const OccupancyMap map = world.driveWith(explorationLike(true), kApproach);
  const StateClassifier fast(map, world.robot);
  StateClassifier reference(map, world.robot);
  reference.setFastPaths(false);
  const double z = map.groundLevel(0.17) + world.robot.sensor_height;
  int free_motions = 0;
  for (double x = 3.6; x <= 5.0; x += 0.35) {
    for (double y = -3.0; y <= 3.6; y += 0.3) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 from(x, y, z);
        const Vec3 to = from + 1.5 * Vec3(std::cos(0.785 * k), std::sin(0.785 * k), 0.0);
        const MotionResult a = fast.classifyMotion(from, to),
                           b = reference.classifyMotion(from, to);
        ASSERT_EQ(a.state, b.state) << from.transpose() << " -> " << to.transpose();
        EXPECT_EQ(a.fraction, b.fraction) << from.transpose() << " -> " << to.transpose();
        if (a.state == StateClass::kFree) ++free_motions;
      }
    }
  }
  EXPECT_GT(free_motions, 50);
}

}  // namespace
}  // namespace gg::map
