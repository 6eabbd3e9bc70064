// Coverage metrics on the hand-checked box room (94 x 94 reachable columns of 0.1 m).
#include <cmath>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/explore/coverage_meter.h"
#include "gg/world/known_map.h"
#include "gg/world/world_builder.h"

namespace gg::explore {
namespace {

class CoverageMeterTest : public ::testing::Test {
 protected:
  CoverageMeterTest()
      : truth_(world::buildWorld(
            config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/unit/box_room.yaml"))),
        floor_(world::analyzeFloor(truth_, robot_)),
        map_(map::MapConfig(), map::chooseFrameOrigin(truth_.bounds(), map::MapConfig())),
        meter_(truth_, floor_, robot_, map_) {}

  map::RobotConfig robot_;
  world::GroundTruth truth_;
  world::FloorAnalysis floor_;
  map::OccupancyMap map_;
  CoverageMeter meter_;
};

TEST_F(CoverageMeterTest, EmptyMapCoversNothing) {
  const Coverage c = meter_.measure(map_);
  EXPECT_NEAR(c.reachable_m2, 88.36, 1e-9);
  EXPECT_EQ(c.observed_m2, 0.0);
  EXPECT_EQ(c.floor_m2, 0.0);
  EXPECT_EQ(c.explored_volume_m3, 0.0);
}

TEST_F(CoverageMeterTest, FullyKnownMapCoversEverything) {
  world::observeGroundTruth(truth_, truth_.bounds(), map_);
  const Coverage c = meter_.measure(map_);
  EXPECT_NEAR(c.observedFraction(), 1.0, 1e-12);
  EXPECT_NEAR(c.floorFraction(), 1.0, 1e-12);
  // The bounds are 12 x 12 x 3.5 m = 504 m^3; map voxels whose centre lies inside are known.
  EXPECT_GT(c.explored_volume_m3, 450.0);
  EXPECT_LE(c.explored_volume_m3, 504.0 + 1e-6);
}

TEST_F(CoverageMeterTest, HalfKnownRoomIsCountedByMapVoxel) {
  // Map voxels with centres below x = 5.0 become known: the voxel [4.8, 5.1) is the last, so the
  // reachable columns with centres 0.35 ... 5.05 m are covered: 48 of 94 along x.
  Aabb half = truth_.bounds();
  half.max.x() = 5.0;
  world::observeGroundTruth(truth_, half, map_);
  const Coverage c = meter_.measure(map_);
  EXPECT_NEAR(c.observed_m2, 48 * 94 * 0.01, 1e-9);
  EXPECT_NEAR(c.floor_m2, 48 * 94 * 0.01, 1e-9);
}

// measure() re-queries only the voxels unknown last time; a meter used all along must agree
// with a fresh one as the map grows, and after voxels are forgotten (setCells(kUnknown)).
TEST_F(CoverageMeterTest, RepeatedMeasuresAgreeWithAFreshMeter) {
  const auto fresh = [this] { return CoverageMeter(truth_, floor_, robot_, map_).measure(map_); };
  EXPECT_EQ(meter_.measure(map_).observed_m2, 0.0);
  Aabb half = truth_.bounds();
  half.max.x() = 5.0;
  world::observeGroundTruth(truth_, half, map_);
  EXPECT_NEAR(meter_.measure(map_).observed_m2, 48 * 94 * 0.01, 1e-9);
  world::observeGroundTruth(truth_, truth_.bounds(), map_);
  Coverage c = meter_.measure(map_);
  EXPECT_NEAR(c.observedFraction(), 1.0, 1e-12);
  // Forget a band of the room at sensor and floor height: both figures drop.
  std::vector<Vec3> band;
  for (double x = 2.05; x < 4.0; x += 0.1) {
    for (double y = 0.05; y < 10.0; y += 0.1) {
      band.emplace_back(x, y, floor_.ground[floor_.index(50, 50)] + robot_.sensor_height);
      band.emplace_back(x, y, floor_.ground[floor_.index(50, 50)] - 0.05);
    }
  }
  map_.setCells(band, CellState::kUnknown);
  c = meter_.measure(map_);
  const Coverage f = fresh();
  EXPECT_LT(c.observedFraction(), 0.9);
  EXPECT_LT(c.floorFraction(), 0.9);
  EXPECT_EQ(c.observed_m2, f.observed_m2);
  EXPECT_EQ(c.floor_m2, f.floor_m2);
}

// measure() revisits only the map tiles written since the last measure: after scans (rays
// from a sensor, whose bounding box is recorded) and cell writes in different parts of the room,
// every figure equals a fresh meter's, and the explored volume the map's own knownVolume().
TEST_F(CoverageMeterTest, IncrementalMeasuresMatchAFreshMeterAndTheMapVolume) {
  const auto check = [this](const char* what) {
    SCOPED_TRACE(what);
    const Coverage c = meter_.measure(map_);
    const Coverage f = CoverageMeter(truth_, floor_, robot_, map_).measure(map_);
    EXPECT_EQ(c.observed_m2, f.observed_m2);
    EXPECT_EQ(c.floor_m2, f.floor_m2);
    EXPECT_NEAR(c.explored_volume_m3, map_.knownVolume(truth_.bounds()).known(), 1e-9);
    EXPECT_NEAR(c.explored_volume_m3, f.explored_volume_m3, 1e-9);
    return c;
  };
  EXPECT_EQ(check("empty").observed_m2, 0.0);
  const double z = floor_.ground[floor_.index(50, 50)] + robot_.sensor_height;
  // A fan of rays from (2, 2) towards the room's far corner, some beyond the insertion range.
  std::vector<Vec3> points;
  for (int i = 0; i <= 40; ++i) {
    const double a = 0.5 * M_PI * i / 40.0;
    points.emplace_back(2.0 + 20.0 * std::cos(a), 2.0 + 20.0 * std::sin(a), z - 0.3);
  }
  map_.insertScan(points, Vec3(2.0, 2.0, z));
  const double after_scan = check("one scan").observed_m2;
  EXPECT_GT(after_scan, 0.0);
  // A second scan elsewhere, without the inner update (as the exploration loop inserts).
  for (Vec3& p : points) p = Vec3(9.0 - (p.x() - 2.0), 9.0 - (p.y() - 2.0), z + 0.2);
  map_.insertScan(points, Vec3(9.0, 9.0, z), /*update_inner=*/false);
  EXPECT_GT(check("two scans").observed_m2, after_scan);
  // Cells set in one corner only.
  Aabb corner = truth_.bounds();
  corner.max.x() = corner.min.x() + 1.5;
  corner.max.y() = corner.min.y() + 1.5;
  world::observeGroundTruth(truth_, corner, map_);
  check("a corner observed");
  EXPECT_EQ(check("nothing written since").observed_m2, meter_.measure(map_).observed_m2);
  world::observeGroundTruth(truth_, truth_.bounds(), map_);
  EXPECT_NEAR(check("everything observed").observedFraction(), 1.0, 1e-12);
}

TEST_F(CoverageMeterTest, DrivingOverTheFloorCoversItsFootprint) {
  // Ground-truth columns within the 0.3 m footprint radius of (8, 5): 8 per quadrant.
  meter_.markDrivenOver(Vec3(8.0, 5.0, 0.75));
  const Coverage c = meter_.measure(map_);
  EXPECT_NEAR(c.floor_m2, 32 * 0.01, 1e-9);
  EXPECT_EQ(c.observed_m2, 0.0);
}

// Input the box room was not built for: its floor at 0.17 m and the whole room at UTM-like
// coordinates (a shifted map frame). Known everywhere is still 100 %, and the sensor-height
// probes sit on the map's quantised ground.
TEST(CoverageMeterInputTest, OddFloorAndFarFrame) {
  world::WorldSpec spec =
      config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/unit/box_room.yaml");
  const Vec3 shift(500001.0, 5000001.0, 0.17);
  spec.bounds.min += shift;
  spec.bounds.max += shift;
  spec.floor_height += shift.z();
  spec.start.x += shift.x();
  spec.start.y += shift.y();
  for (world::WallSpec& w : spec.walls) {
    w.from += shift.head<2>();
    w.to += shift.head<2>();
  }
  const map::RobotConfig robot;
  const world::GroundTruth truth = world::buildWorld(spec);
  const world::FloorAnalysis floor = world::analyzeFloor(truth, robot);
  map::OccupancyMap map(map::MapConfig(), map::chooseFrameOrigin(truth.bounds(), map::MapConfig()));
  ASSERT_FALSE(map.frameOrigin().isZero());
  CoverageMeter meter(truth, floor, robot, map);
  EXPECT_EQ(meter.measure(map).observed_m2, 0.0);
  world::observeGroundTruth(truth, truth.bounds(), map);
  const Coverage c = meter.measure(map);
  EXPECT_NEAR(c.reachable_m2, floor.reachable_area_m2, 1e-9);
  EXPECT_NEAR(c.observedFraction(), 1.0, 1e-12);
  EXPECT_NEAR(c.floorFraction(), 1.0, 1e-12);
}

}  // namespace
}  // namespace gg::explore

namespace gg::explore {
namespace {

// Graph reach on the box room (reachable: 94 x 94 columns, x and y in [0.3, 9.7]): one node at
// the centre reaches the columns whose centres lie within 1 m, counted here by hand; a node one
// metre higher (another storey) reaches nothing; two far apart nodes add up.
TEST_F(CoverageMeterTest, GraphReachCountsColumnsNearNodesOnTheSameGround) {
  const double h = robot_.sensor_height;
  std::size_t within = 0;
  for (int j = 0; j < floor_.ny; ++j) {
    for (int i = 0; i < floor_.nx; ++i) {
      if (!floor_.reachable[floor_.index(i, j)]) continue;
      const Vec2 c = truth_.grid().cellCenter(world::Index3(i, j, 0)).head<2>();
      if ((c - Vec2(5.0, 5.0)).norm() <= 1.0) ++within;
    }
  }
  EXPECT_NEAR(within * 0.01, 3.14159, 0.05);  // a 1 m disc of 0.1 m columns
  const double one = graphReach(truth_, floor_, {Vec3(5.0, 5.0, h)}, h, 0.3);
  EXPECT_DOUBLE_EQ(one, static_cast<double>(within) / floor_.reachable_cells);
  EXPECT_EQ(graphReach(truth_, floor_, {Vec3(5.0, 5.0, h + 1.0)}, h, 0.3), 0.0);
  const double two = graphReach(truth_, floor_, {Vec3(5.0, 5.0, h), Vec3(2.0, 2.0, h)}, h, 0.3);
  EXPECT_DOUBLE_EQ(two, 2.0 * one);
  EXPECT_EQ(graphReach(truth_, floor_, {}, h, 0.3), 0.0);
}

}  // namespace
}  // namespace gg::explore
