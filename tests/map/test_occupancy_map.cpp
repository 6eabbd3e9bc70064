#include <cmath>

#include "support/map_builders.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/map/occupancy_map.h"

namespace gg::map {
namespace {

TEST(MapConfigTest, DefaultsAreDsvpAndValid) {
  MapConfig c;
  EXPECT_DOUBLE_EQ(c.resolution, 0.3);
  EXPECT_DOUBLE_EQ(c.prob_hit, 0.65);
  EXPECT_DOUBLE_EQ(c.prob_miss, 0.4);
  EXPECT_DOUBLE_EQ(c.clamp_min, 0.12);
  EXPECT_DOUBLE_EQ(c.clamp_max, 0.97);
  EXPECT_DOUBLE_EQ(c.occupancy_threshold, 0.7);
  EXPECT_NO_THROW(c.validate());
}

TEST(MapConfigTest, RejectsNegativeAndNanWithKeyName) {
  MapConfig c;
  c.resolution = -0.1;
  try {
    c.validate();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("map.resolution"), std::string::npos) << e.what();
  }
  c = MapConfig();
  c.max_range = std::nan("");
  EXPECT_THROW(c.validate(), ConfigError);
  c = MapConfig();
  c.occupancy_threshold = 0.99;
  EXPECT_THROW(c.validate(), ConfigError);
}

TEST(OccupancyMapTest, ScanCarvesFreeSpaceAndMarksHitsAfterTwoScans) {
  OccupancyMap map{MapConfig()};
  const Vec3 origin(0.15, 0.15, 0.75);
  const std::vector<Vec3> hit = {Vec3(3.15, 0.15, 0.75)};
  map.insertScan(hit, origin);
  EXPECT_EQ(map.cellState(Vec3(1.5, 0.15, 0.75)), CellState::kFree);
  // DSVP's hit probability 0.65 is below its 0.7 threshold: one hit leaves the cell free.
  EXPECT_EQ(map.cellState(Vec3(3.15, 0.15, 0.75)), CellState::kFree);
  map.insertScan(hit, origin);
  EXPECT_EQ(map.cellState(Vec3(3.15, 0.15, 0.75)), CellState::kOccupied);
  EXPECT_EQ(map.cellState(Vec3(-3.0, 0.15, 0.75)), CellState::kUnknown);
}

TEST(OccupancyMapTest, MissBeyondMaxRangeCarvesFreeSpaceOnly) {
  MapConfig c;
  c.max_range = 5.0;
  OccupancyMap map{c};
  const Vec3 origin(0.15, 0.15, 0.75);
  const std::vector<Vec3> miss = {Vec3(0.15 + 5.3, 0.15, 0.75)};
  map.insertScan(miss, origin);
  map.insertScan(miss, origin);
  EXPECT_EQ(map.cellState(Vec3(4.5, 0.15, 0.75)), CellState::kFree);
  EXPECT_EQ(map.cellState(Vec3(5.4, 0.15, 0.75)), CellState::kUnknown);
}

TEST(OccupancyMapTest, KnownVolumeClipsToBox) {
  OccupancyMap map{MapConfig()};
  test::fillBox(map, Vec3(0, 0, 0), Vec3(3, 3, 0.3), CellState::kOccupied);
  test::fillBox(map, Vec3(0, 0, 0.3), Vec3(3, 3, 2.1), CellState::kFree);
  Aabb box{Vec3(0, 0, 0), Vec3(1.5, 3, 2.1)};
  const KnownVolume v = map.knownVolume(box);
  EXPECT_NEAR(v.occupied, 1.5 * 3 * 0.3, 1e-6);
  EXPECT_NEAR(v.free, 1.5 * 3 * 1.8, 1e-6);
  EXPECT_NEAR(map.knownVolume(Aabb{Vec3(10, 10, 0), Vec3(11, 11, 1)}).known(), 0.0, 1e-12);
}

}  // namespace
}  // namespace gg::map
