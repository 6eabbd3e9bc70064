// Steps in the terrain evidence (issue 23, the garage's 0.1 m ramp treads): the shadow a step's
// edge casts on the floor below it, a pit beside a step's lower side, and a riser inside a cell.
#include <cmath>
#include <vector>

#include "map/approach.h"
#include <gtest/gtest.h>

#include "gg/map/occupancy_map.h"
#include "gg/map/state_classifier.h"
#include "gg/map/terrain_evidence.h"
#include "gg/world/body_check.h"

namespace gg::map {
namespace {

// Seen from the upper side 3 m away, a 0.1 m step down hides the lower floor just beyond its
// edge (0.4 m of it): those cells hold passes below the upper floor and no return of their own.
// The returns of the lower floor beyond the shadow show it a step, not a drop: the robot
// may stand across the edge, as the ground truth says. The pit's rim seen from as far stays a
// drop: its floor lies deeper than a step.
TEST(DropEvidenceTest, TheShadowOfAStepDownIsNoDrop) {
  const Approach step("step_down.yaml");
  MapConfig config;
  config.keep_occupied = true;
  config.terrain_resolution = 0.1;
  config.step_shadows = true;
  const OccupancyMap map = step.driveWith(config, {Vec2(1.0, 0.3), Vec2(2.0, 0.3)});
  const TerrainEvidence& e = *map.terrain();
  int shadowed = 0;
  for (std::int64_t ix = e.index(5.0); ix < e.index(5.4); ++ix) {
    const TerrainEvidence::Cell c = e.at(ix, e.index(0.3));
    if (c.pass_min < 0.16f && std::isinf(c.hit_min)) ++shadowed;
  }
  ASSERT_GE(shadowed, 1) << "no shadow beyond the edge: the test shows nothing";
  const world::BodyCheck truth(step.truth.grid(), step.robot, step.truth.unknownCells());
  const StateClassifier classify(map, step.robot);
  const double ground = map.groundLevel(0.17);
  config.step_shadows = false;
  const OccupancyMap strict = step.driveWith(config, {Vec2(1.0, 0.3), Vec2(2.0, 0.3)});
  const StateClassifier classify_strict(strict, step.robot);
  for (const double x : {4.8, 4.9, 5.0}) {
    ASSERT_FALSE(std::isnan(truth.groundAt(x, 0.3, 0.17))) << x;
    const StateResult s = classify.classifyAt(x, 0.3, ground);
    EXPECT_NE(s.reason, StateReason::kDrop) << x << ": " << describe(s, step.robot);
    // Without the rule (MapConfig::step_shadows off) the shadow is a drop.
    EXPECT_EQ(classify_strict.classifyAt(x, 0.3, ground).reason, StateReason::kDrop) << x;
  }
  config.step_shadows = true;
  const Approach pit("odd_floor_pit.yaml");
  const OccupancyMap pit_map = pit.driveWith(config, {Vec2(1.0, 0.3), Vec2(2.0, 0.3)});
  const StateClassifier classify_pit(pit_map, pit.robot);
  const StateResult rim =
      classify_pit.classifyAt(5.0 - pit.robot.radius + 0.08, 0.3, pit_map.groundLevel(0.17));
  EXPECT_EQ(rim.reason, StateReason::kDrop) << describe(rim, pit.robot);
}

// The step's shadow excuses a pit's cells only where the pit's floor was not seen. Hand-made
// scans: the robot's floor at 0.17 m ends at x = 5; beyond it, south of y = 0, a step's lower
// side at 0.07 m, and north of it a pit whose floor lies at -0.33 m. A ray from far grazes the
// pit's row at y = 0.45 just below the floor (0.15 m down to 0.10 m over x = 5.05 to 5.35), as
// rays beside a ramp's side graze the deck below it from up the ramp, and the step's lower side
// lies within the shadow reach of those cells: alone, they are the step's shadow. Seen from
// above the pit (its floor's returns, and the rays that reach them), they are a drop.
OccupancyMap stepBesidePitMap(bool pit_returns) {
  MapConfig config;
  config.keep_occupied = true;
  config.terrain_resolution = 0.1;
  config.step_shadows = true;
  OccupancyMap map(config);
  const Vec3 above(4.75, 0.45, 0.92);
  std::vector<Vec3> seen;
  for (double x = 4.05; x < 5.0; x += 0.1) {
    for (double y = -0.25; y < 1.2; y += 0.1) seen.push_back(Vec3(x, y, 0.17));
  }
  for (double x = 5.05; x < 5.8; x += 0.1) {
    for (double y = -0.55; y < 0.0; y += 0.1) seen.push_back(Vec3(x, y, 0.07));
  }
  const double slope = (0.92 - 0.15) / 5.05;  // from x = 0 to a pass of 0.15 m over x = 5.05
  for (int i = 0; i < 3; ++i) {
    map.insertScan(seen, above);
    map.insertScan({Vec3(0.0 + (0.92 + 0.33) / slope, 0.45, -0.33)}, Vec3(0.0, 0.45, 0.92));
    if (!pit_returns) continue;
    for (double x = 5.05; x < 5.4; x += 0.1) {
      map.insertScan({Vec3(x, 0.45, -0.33)}, Vec3(x, 0.45, 0.92));
    }
  }
  return map;
}

TEST(DropEvidenceTest, APitBesideAStepIsADropWhereItsFloorWasSeen) {
  RobotConfig robot;
  robot.unobserved_floor = RobotConfig::UnobservedFloor::kAssumeLevel;
  for (const bool pit_returns : {true, false}) {
    const OccupancyMap map = stepBesidePitMap(pit_returns);
    const TerrainEvidence& e = *map.terrain();
    const TerrainEvidence::Cell c = e.at(e.index(5.05), e.index(0.45));
    ASSERT_LT(c.pass_min, 0.16f);
    ASSERT_GT(c.pass_min, 0.1f);
    ASSERT_EQ(std::isinf(c.hit_min), !pit_returns);
    const StateClassifier classify(map, robot);
    const StateResult s = classify.classifyAt(4.75, 0.45, map.groundLevel(0.17));
    if (pit_returns) {
      EXPECT_EQ(s.reason, StateReason::kDrop) << describe(s, robot);
    } else {
      EXPECT_NE(s.reason, StateReason::kDrop) << describe(s, robot);
    }
  }
}

// A cell holding a riser reads as the riser's top, as the ground truth's cell does: beside the
// 0.28 m ledge, a footprint that covers the ledge face's cells and none beyond them spans a
// step the ground truth refuses, while the lowest returns (the face's foot, on the floor) show
// none. Short of the face, the floor stays free.
TEST(DropEvidenceTest, ACellHoldingARiserReadsAsItsTop) {
  const Approach world("low_ledge.yaml");
  const OccupancyMap map = world.drive(0.1);
  const TerrainEvidence& e = *map.terrain();
  const TerrainEvidence::Cell face = e.at(e.index(5.05), e.index(0.3));
  ASSERT_LT(face.hit_min, 0.25f) << "the face's foot holds no return: the test shows nothing";
  ASSERT_LT(face.pass_min, 0.55f) << "no ray grazed the ledge's top";
  const world::BodyCheck truth(world.truth.grid(), world.robot, world.truth.unknownCells());
  const StateClassifier classify(map, world.robot);
  const double ground = map.groundLevel(0.17);
  for (const double x : {4.76, 4.8, 4.83}) {
    ASSERT_TRUE(std::isnan(truth.groundAt(x, 0.3, 0.17))) << x << ": the ground truth allows it";
    // The ground truth's reason: the footprint spans a step (without the riser's top, the
    // voxels' ground rose to the voxel holding the face and the body met the ledge from there).
    const StateResult s = classify.classifyAt(x, 0.3, ground);
    EXPECT_EQ(s.reason, StateReason::kRoughTerrain) << x << ": " << describe(s, world.robot);
    EXPECT_GT(s.step_m, 0.2) << x;
  }
  for (const double x : {4.2, 4.4, 4.6}) {
    ASSERT_FALSE(std::isnan(truth.groundAt(x, 0.3, 0.17))) << x;
    const StateResult s = classify.classifyAt(x, 0.3, ground);
    EXPECT_EQ(s.state, StateClass::kFree) << x << ": " << describe(s, world.robot);
  }
}

}  // namespace
}  // namespace gg::map
