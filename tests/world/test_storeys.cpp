// Storeys: decks, ramps and slab openings in the world format, the fill across ramps onto floor
// stacked over floor already reached, and the storey split (issue #23).
#include <array>
#include <cmath>
#include <string>

#include "support/validation_message.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/io/top_view.h"
#include "gg/world/reachability.h"
#include "gg/world/world_builder.h"

namespace gg::world {
namespace {

const std::string kWorlds = std::string(GG_CONFIGS_DIR) + "/worlds/";

class TwoDecksTest : public ::testing::Test {
 protected:
  TwoDecksTest()
      : truth_(buildWorld(config::loadWorldSpec(kWorlds + "unit/two_decks.yaml"))),
        floor_(analyzeFloor(truth_, robot_)) {}

  // The cells of the column holding (x, y).
  std::vector<FloorCell> cellsAt(double x, double y) const {
    const auto l = truth_.grid().localIndex(Vec3(x, y, 1.0));
    std::vector<FloorCell> out;
    for (std::int32_t c = floor_.column_first[floor_.index(l->x(), l->y())]; c >= 0;
         c = floor_.next_in_column[c]) {
      out.push_back(floor_.cells[c]);
    }
    return out;
  }

  map::RobotConfig robot_;
  GroundTruth truth_;
  FloorAnalysis floor_;
};

TEST_F(TwoDecksTest, TheDeckIsASecondStoreyReachedUpTheRamp) {
  ASSERT_EQ(floor_.storeys.size(), 2u);
  EXPECT_EQ(floor_.start_storey, 0);
  // The floor's cells are 0.1 m: its top is the top of the cell holding 0.17 m, the deck's that
  // of the cell holding 2.27 m.
  EXPECT_NEAR(floor_.storeys[0].min_ground, 0.2, 1e-9);
  EXPECT_NEAR(floor_.storeys[1].max_ground, 2.3, 1e-9);
  EXPECT_NEAR(floor_.storeys[1].mean_ground, 2.3, 0.1);
  EXPECT_NEAR(floor_.storeys[0].mean_ground, 0.2, 0.1);
  // Each storey is far more than the ramp: both decks are nearly 24 m x 10 m.
  EXPECT_GT(floor_.storeys[0].area_m2, 150.0);
  EXPECT_GT(floor_.storeys[1].area_m2, 150.0);
  EXPECT_NEAR(floor_.storeys[0].area_m2 + floor_.storeys[1].area_m2, floor_.reachable_area_m2,
              1e-9);
  EXPECT_EQ(floor_.reachable_cells, floor_.cells.size());
}

TEST_F(TwoDecksTest, AColumnUnderTheDeckHoldsOneCellPerStoreyAndTheDeckIsNotTheFloorsGround) {
  const std::vector<FloorCell> c = cellsAt(6.05, 5.05);
  ASSERT_EQ(c.size(), 2u);
  // The fill reached the floor first: the deck above it is a ceiling there, never its ground.
  EXPECT_NEAR(c[0].ground, 0.2, 1e-9);
  EXPECT_EQ(c[0].storey, 0);
  EXPECT_NEAR(c[1].ground, 2.3, 1e-9);
  EXPECT_EQ(c[1].storey, 1);
  // The column's per-column view shows the first.
  const auto l = truth_.grid().localIndex(Vec3(6.05, 5.05, 1.0));
  EXPECT_NEAR(floor_.ground[floor_.index(l->x(), l->y())], 0.2, 1e-9);
}

TEST_F(TwoDecksTest, ObstaclesBelongToTheirOwnStorey) {
  // The car stands on the deck: its columns are floor below, not on the deck.
  std::vector<FloorCell> c = cellsAt(10.05, 2.95);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].storey, 0);
  // The crate stands on the floor: its columns are deck above, not floor below.
  c = cellsAt(15.05, 4.05);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].storey, 1);
  // Under the well, west of the ramp's foot: floor only.
  c = cellsAt(3.55, 8.55);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].storey, 0);
}

TEST_F(TwoDecksTest, TheRampRisesThroughTheWellWithSpaceBelowItsSlab) {
  const DenseGrid& g = truth_.grid();
  // The well: no deck over the ramp; the deck on both sides of it.
  EXPECT_EQ(g.at(*g.localIndex(Vec3(10.05, 8.05, 2.15))), CellState::kFree);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(10.05, 6.05, 2.15))), CellState::kOccupied);
  // Halfway up (x 11.55: 0.17 + 2.1 * 7.45 / 14.9 = 1.22 m) the ramp is a 0.3 m slab.
  EXPECT_EQ(g.at(*g.localIndex(Vec3(11.55, 8.65, 1.15))), CellState::kOccupied);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(11.55, 8.65, 0.85))), CellState::kFree);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(11.55, 8.65, 0.45))), CellState::kFree);
  // The railing stands on the deck, not on the floor.
  EXPECT_EQ(g.at(*g.localIndex(Vec3(3.02, 8.0, 2.27 + 0.35))), CellState::kOccupied);
  EXPECT_EQ(g.at(*g.localIndex(Vec3(3.02, 8.0, 0.17 + 0.35))), CellState::kFree);
}

// The top view draws one panel per storey: the crate on the floor is an obstacle in the floor's
// panel and reachable deck in the deck's; the car on the deck the other way round.
TEST_F(TwoDecksTest, TheTopViewHasAPanelPerStorey) {
  const io::RgbImage one = io::renderTopView(truth_, floor_);
  const int scale = 600 / floor_.nx + (600 % floor_.nx != 0);
  ASSERT_EQ(one.width % 2, 0);
  const int panel = (one.width - 12) / 2;
  ASSERT_EQ(panel, floor_.nx * scale);
  const int label = one.height - floor_.ny * scale;
  ASSERT_GT(label, 0);
  const auto pixel = [&](int p, double x, double y) {
    const auto l = truth_.grid().localIndex(Vec3(x, y, 1.0));
    const int px = p * (panel + 12) + l->x() * scale + scale / 2;
    const int py = label + (floor_.ny - 1 - l->y()) * scale + scale / 2;
    const std::size_t k = (static_cast<std::size_t>(py) * one.width + px) * 3;
    return std::array<int, 3>{one.rgb[k], one.rgb[k + 1], one.rgb[k + 2]};
  };
  const std::array<int, 3> green{150, 215, 140}, dark{70, 70, 70};
  EXPECT_EQ(pixel(0, 15.05, 4.05), dark);   // the crate, on the floor
  EXPECT_EQ(pixel(1, 15.05, 4.05), green);  // the deck above it
  EXPECT_EQ(pixel(0, 10.05, 2.95), green);  // the floor under the car
  EXPECT_EQ(pixel(1, 10.05, 2.95), dark);   // the car, on the deck
}

// The storey split never cuts floor that is nowhere stacked, whatever its slopes and steps:
// the sloped, noisy field, and the default world with its stage, loading dock, ramps and pit.
TEST(StoreysTest, WorldsWithoutStackedFloorAreOneStorey) {
  for (const char* name : {"outdoor.yaml", "indoor_corridors.yaml", "railing_room.yaml"}) {
    const GroundTruth truth = buildWorld(config::loadWorldSpec(kWorlds + name));
    const FloorAnalysis f = analyzeFloor(truth, map::RobotConfig());
    ASSERT_EQ(f.storeys.size(), 1u) << name;
    EXPECT_EQ(f.storeys[0].cells, f.cells.size()) << name;
    // One cell per reachable column.
    std::size_t columns = 0;
    for (const std::uint8_t r : f.reachable) columns += r;
    EXPECT_EQ(columns, f.cells.size()) << name;
  }
}

// Stairs are impassable for this robot (its 0.6 m footprint spans two or three 0.28 m treads,
// beyond the 0.2 m step limit) and must read so: the upper floor is reached by the ramp only.
TEST(StoreysTest, TheTwoStoreyOfficeIsClimbedByItsRampNotItsStairs) {
  WorldSpec spec = config::loadWorldSpec(kWorlds + "office_two_storey.yaml");
  const FloorAnalysis f = analyzeFloor(buildWorld(spec), map::RobotConfig());
  ASSERT_EQ(f.storeys.size(), 2u);
  EXPECT_NEAR(f.storeys[1].mean_ground, 3.0, 1e-9);
  EXPECT_GT(f.storeys[1].area_m2, 400.0);
  // No cell on the flight's treads above its first steps.
  const GroundTruth truth = buildWorld(spec);
  const DenseGrid& g = truth.grid();
  int treads = 0;
  for (const FloorCell& c : f.cells) {
    const Vec3 p = g.cellCenter(Index3(c.i, c.j, 0));
    const bool on_flight = p.x() > 33.0 && p.x() < 38.04 && p.y() > 12.0 && p.y() < 13.2;
    treads += on_flight && c.ground > 0.5;
  }
  EXPECT_EQ(treads, 0);
  // Without the ramp the stair leads nowhere: one storey, nothing above half a metre.
  spec.ramps.clear();
  const FloorAnalysis no_ramp = analyzeFloor(buildWorld(spec), map::RobotConfig());
  ASSERT_EQ(no_ramp.storeys.size(), 1u);
  EXPECT_LT(no_ramp.storeys[0].max_ground, 0.5);
}

TEST(StoreysTest, SlabsAndBasesAreValidatedWithTheElementNamed) {
  WorldSpec spec = config::loadWorldSpec(kWorlds + "unit/two_decks.yaml");
  const auto message = [](const WorldSpec& v) { return test::validationMessage(v); };
  WorldSpec bad = spec;
  bad.slabs[0].openings[0].min = Vec2(30.0, 1.0);
  bad.slabs[0].openings[0].max = Vec2(31.0, 2.0);
  EXPECT_NE(message(bad).find("slabs[0].openings[0]"), std::string::npos) << message(bad);
  bad = spec;
  bad.slabs[0].thickness = -0.3;
  EXPECT_NE(message(bad).find("slabs[0]"), std::string::npos) << message(bad);
  bad = spec;
  bad.ramps[0].thickness = 0.0;
  EXPECT_NE(message(bad).find("ramps[0]"), std::string::npos) << message(bad);
  bad = spec;
  bad.railings[1].base = std::nan("");
  EXPECT_NE(message(bad).find("railings[1]"), std::string::npos) << message(bad);
  EXPECT_EQ(message(spec), "");
}

}  // namespace
}  // namespace gg::world
