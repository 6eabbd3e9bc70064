// Terrain evidence: the rays' exact heights at 0.1 m cells, and the classifier's drop rule that
// reads them, on a world whose floor lies at an odd height and whose pit rim lies inside a voxel.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "map/approach.h"
#include <gtest/gtest.h>

#include "gg/common/cell_state.h"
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
  // A lower pass replaces a higher one; a higher one changes nothing (the only change is the
  // return's new height in the last cell).
  changed.clear();
  e.insertRay(Vec3(0.05, 0.05, 2.0), Vec3(1.05, 0.05, 1.0), true, 0.01, changed);
  EXPECT_NEAR(e.at(3, 0).pass_min, 0.65, 1e-6);
  ASSERT_EQ(changed.size(), 1U);
  EXPECT_EQ(changed[0].x, 10);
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
    world::Refusal why;
    EXPECT_TRUE(std::isnan(truth.groundAt(x, y, 0.17, &why))) << y;
    EXPECT_EQ(why.kind, world::RefusalKind::kDrop) << why.text;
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
    // The first refused sample meets the edge, which the ground truth refuses too: the body
    // reaches the platform's side (its returns above the clearance), or the footprint straddles
    // the edge (a 0.4 m spread of the exact heights).
    const StateResult s = classify_with.classify(m.failure_point);
    EXPECT_TRUE(std::isnan(truth.groundAt(m.failure_point.x(), m.failure_point.y(), 0.17))) << y;
    EXPECT_TRUE(s.reason == StateReason::kRoughTerrain || s.reason == StateReason::kBodyCollision)
        << y << ": " << describe(s, world.robot);
    if (s.reason == StateReason::kRoughTerrain) {
      EXPECT_NEAR(s.step_m, 0.4, 0.02) << y;
    }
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

TEST(TerrainEvidenceTest, ReturnsAreBinnedByHeightAndFoundUnderADisc) {
  TerrainEvidence e(0.1);
  std::vector<TerrainEvidence::Index> changed;
  // The sensor at 0.75 m: the tile's bins start 40 bins (2 m) below it, at -1.25 m.
  e.insertRay(Vec3(0.05, 0.05, 0.75), Vec3(1.05, 0.05, 0.42), /*hit=*/true, 0.0, changed);
  EXPECT_NEAR(e.binBottom(10, 0, 0), -1.25, 1e-9);
  const TerrainEvidence::Cell c = e.at(10, 0);
  ASSERT_NE(c.hit_bins, 0U);
  const int k = __builtin_ctzll(c.hit_bins);
  EXPECT_EQ(c.hit_bins, std::uint64_t{1} << k);
  EXPECT_NEAR(e.binBottom(10, 0, k), 0.40, 1e-9);
  // The same bin again is no change; another height in the cell is one.
  changed.clear();
  e.insertRay(Vec3(0.05, 0.05, 0.75), Vec3(1.06, 0.05, 0.44), true, 0.0, changed);
  EXPECT_TRUE(changed.empty());
  e.insertRay(Vec3(0.05, 0.05, 0.75), Vec3(1.06, 0.05, 0.52), true, 0.0, changed);
  EXPECT_EQ(changed.size(), 1U);
  // The cell is [1.0, 1.1) x [0, 0.1): a disc overlapping it finds its returns in a band that
  // wholly contains their bins, and not in a band that cuts them or passes below them.
  const auto under = [&](double x, double y) { return e.returnsUnder(Vec2(x, y), 0.3, 0.0, 0.5); };
  const TerrainEvidence::DiscReturns r = under(0.75, 0.05);
  EXPECT_TRUE(r.inBand(0.4, 0.45));
  EXPECT_TRUE(r.inBand(0.5, 0.6));
  EXPECT_FALSE(r.inBand(0.41, 0.5));
  EXPECT_FALSE(r.inBand(0.0, 0.4));
  EXPECT_FALSE(r.inBand(0.6, 2.0));
  EXPECT_FALSE(r.inBand(0.6, std::nan("")));
  // Its lowest return, within [0, 0.5], is a floor return of a disc that holds its centre
  // (1.05, 0.05), and none of a disc that only overlaps it.
  EXPECT_EQ(r.floor_count, 0);
  const TerrainEvidence::DiscReturns holding = under(0.8, 0.05);
  ASSERT_EQ(holding.floor_count, 1);
  EXPECT_NEAR(holding.floor_min, 0.42, 1e-6);
  // Touching the cell's face is no overlap; a disc 1 cm further does overlap.
  EXPECT_FALSE(under(0.70, 0.05).inBand(0.0, 2.0));
  EXPECT_TRUE(under(0.71, 0.05).inBand(0.0, 2.0));
  EXPECT_FALSE(under(1.05, 0.45).inBand(0.0, 2.0));
  EXPECT_FALSE(under(0.75, 0.05).inBand(0.0, 0.3));
}

TEST(BodyEvidenceTest, TheReturnsShowTheJambsThatTheVoxelsLose) {
  const Approach world("door_jamb.yaml");
  // Along the wall 1.5 m in front of it, then through the door along its centre line, y = 0.1.
  const std::vector<Vec2> path{Vec2(2.4, -2.5), Vec2(2.4, 2.5), Vec2(2.4, 0.1), Vec2(6.0, 0.1)};
  OccupancyMap with = world.driveAlong(0.1, path), without = world.driveAlong(0.0, path);
  // The state of the default world's map where the robot grazed a jamb (seed 1): the rays
  // through the door had made the jamb's voxel column free above the floor before the hits on
  // the jamb's part of it could make it occupied. Here the scans leave those voxels occupied, so
  // they are set free as they were there.
  std::vector<Vec3> lost;
  for (const double y : {-0.45, 0.75}) {
    for (double z = 0.45; z < 2.5; z += 0.3) lost.emplace_back(4.05, y, z);
  }
  with.setCells(lost, CellState::kFree);
  without.setCells(lost, CellState::kFree);
  const StateClassifier classify_with(with, world.robot), classify_without(without, world.robot);
  const world::BodyCheck truth(world.truth.grid(), world.robot, world.truth.unknownCells());
  const double ground = with.groundLevel(0.17);
  ASSERT_NEAR(ground, 0.3, 1e-9);
  // Every state around the door whose body the ground truth finds in a jamb is refused with the
  // evidence; the voxels alone let some of them through.
  int refused_by_truth = 0, missed_without = 0;
  for (double x = 3.3; x <= 4.7; x += 0.02) {
    for (double y = -0.9; y <= 1.2; y += 0.02) {
      world::Refusal why;
      if (!std::isnan(truth.groundAt(x, y, 0.17, &why))) continue;
      if (why.kind != world::RefusalKind::kBodyCollision) continue;
      ++refused_by_truth;
      if (classify_without.classifyAt(x, y, ground).state == StateClass::kFree) ++missed_without;
      const StateResult s = classify_with.classifyAt(x, y, ground);
      EXPECT_EQ(s.state, StateClass::kOccupied) << x << " " << y << ": " << why.text;
    }
  }
  EXPECT_GT(refused_by_truth, 400);
  EXPECT_GT(missed_without, 0);
  // Motions: the check once along each motion (then per sample where it may hit) gives what the
  // per-sample check of the reference path gives, sample for sample; some motions only the
  // evidence refuses.
  StateClassifier exact(with, world.robot);
  exact.setFastPaths(false);
  const double z = ground + world.robot.sensor_height;
  int motions = 0, refused_by_evidence = 0;
  for (double x = 3.0; x <= 5.0; x += 0.25) {
    for (double y = -1.0; y <= 1.25; y += 0.25) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 from(x, y, z);
        const Vec3 to = from + 1.2 * Vec3(std::cos(0.785 * k), std::sin(0.785 * k), 0.0);
        const MotionResult fast = classify_with.classifyMotion(from, to);
        const MotionResult ref = exact.classifyMotion(from, to);
        ++motions;
        ASSERT_EQ(fast.state, ref.state) << from.transpose() << " -> " << to.transpose();
        EXPECT_EQ(fast.fraction, ref.fraction) << from.transpose() << " -> " << to.transpose();
        EXPECT_EQ(fast.last_valid_fraction, ref.last_valid_fraction);
        if (fast.state == StateClass::kOccupied &&
            classify_without.classifyMotion(from, to).state != StateClass::kOccupied) {
          ++refused_by_evidence;
        }
      }
    }
  }
  EXPECT_EQ(motions, 9 * 10 * 8);
  // The pass along a segment holds what the disc at any point of it holds (map frame: the
  // test's maps have their frame at the origin).
  const TerrainEvidence& e = *with.terrain();
  const double r = world.robot.footprintRadius();
  for (int k = 0; k < 16; ++k) {
    const Vec2 a(3.2, -0.8 + 0.1 * k), b(4.9, 1.1 - 0.05 * k);
    const TerrainEvidence::DiscReturns along = e.returnsAlong(a, b, r, 0.0, 0.5);
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      const TerrainEvidence::DiscReturns under = e.returnsUnder(a + t * (b - a), r, 0.0, 0.5);
      EXPECT_EQ(under.bins & ~along.bins, 0U) << k << " " << t;
      EXPECT_EQ(under.bin0, along.bin0);
      EXPECT_LE(along.floor_min, under.floor_min) << k << " " << t;
    }
  }
  EXPECT_GT(refused_by_evidence, 0);
  // The door stays open: the drive through it is free with the evidence.
  const double sensor_z = ground + world.robot.sensor_height;
  const MotionResult m =
      classify_with.classifyMotion(Vec3(2.0, 0.15, sensor_z), Vec3(5.5, 0.15, sensor_z));
  EXPECT_EQ(m.state, StateClass::kFree)
      << describe(classify_with.classify(m.failure_point), world.robot);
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

// A tile holds the evidence of one level: reached by a ray from a sensor more than kRebase above
// the one it was set up for (the garage's middle deck over its ground floor), it starts afresh,
// and its cells are reported changed; a sensor nearer keeps what it holds.
TEST(TerrainEvidenceTest, ATileStartsAfreshForASensorOnAnotherLevel) {
  TerrainEvidence e(0.1);
  std::vector<TerrainEvidence::Index> changed;
  e.insertRay(Vec3(0.05, 0.05, 0.75), Vec3(1.05, 0.05, 0.0), true, 0.0, changed);
  ASSERT_FLOAT_EQ(e.at(10, 0).hit_min, 0.0f);
  ASSERT_LT(e.at(5, 0).pass_min, 0.75f);
  // 1.2 m higher: the same level as far as the tile is concerned; the lower return stays.
  e.insertRay(Vec3(0.05, 0.05, 1.95), Vec3(1.05, 0.05, 1.2), true, 0.0, changed);
  EXPECT_FLOAT_EQ(e.at(10, 0).hit_min, 0.0f);
  // 2.8 m higher: a deck; the ground floor's evidence goes, the deck's is kept.
  changed.clear();
  e.insertRay(Vec3(0.05, 0.05, 3.55), Vec3(1.05, 0.05, 2.8), true, 0.0, changed);
  EXPECT_FLOAT_EQ(e.at(10, 0).hit_min, 2.8f);
  EXPECT_GE(e.at(5, 0).pass_min, 2.8f);
  EXPECT_GE(changed.size(),
            static_cast<std::size_t>(TerrainEvidence::kTile * TerrainEvidence::kTile));
}

}  // namespace
}  // namespace gg::map
