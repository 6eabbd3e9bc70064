// Coverage and graph reach per storey on the two-deck world (issue #23): what the map knows on
// the deck counts for the deck only, and a node on the deck reaches the deck only.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/explore/coverage_meter.h"
#include "gg/explore/graph_reach_meter.h"
#include "gg/gain/unknown_gain.h"
#include "gg/map/state_classifier.h"
#include "gg/world/known_map.h"
#include "gg/world/world_builder.h"

namespace gg::explore {
namespace {

class StoreyCoverageTest : public ::testing::Test {
 protected:
  StoreyCoverageTest()
      : truth_(world::buildWorld(
            config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/unit/two_decks.yaml"))),
        floor_(world::analyzeFloor(truth_, robot_)),
        map_(map::MapConfig(), map::chooseFrameOrigin(truth_.bounds(), map::MapConfig())) {}

  // Cells of a storey whose column centre satisfies `pred`, counted from the floor analysis.
  template <typename P>
  std::size_t count(int storey, P pred) const {
    std::size_t n = 0;
    for (const world::FloorCell& c : floor_.cells) {
      const Vec3 p = truth_.grid().cellCenter(world::Index3(c.i, c.j, 0));
      n += c.storey == storey && pred(p.x(), p.y());
    }
    return n;
  }

  map::RobotConfig robot_;
  world::GroundTruth truth_;
  world::FloorAnalysis floor_;
  map::OccupancyMap map_;
};

TEST_F(StoreyCoverageTest, AKnownDeckCountsForTheDeckAlone) {
  ASSERT_EQ(floor_.storeys.size(), 2u);
  // The map knows the ground truth west of x = 3 (the well's west edge) and above z = 2.6: the
  // deck's sensor height there (its 2.3 m ground in 0.3 m voxels: 2.4 + 0.75) but not the
  // floor's (0.2 m ground: 0.3 + 0.75).
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, 2.6), Vec3(3.0, 10.5, 4.5)}, map_);
  const CoverageMeter meter(truth_, floor_, robot_, map_);
  const Coverage c = meter.measure(map_);
  ASSERT_EQ(c.storeys.size(), 2u);
  EXPECT_NEAR(c.storeys[0].reachable_m2, floor_.storeys[0].area_m2, 1e-9);
  EXPECT_NEAR(c.storeys[1].reachable_m2, floor_.storeys[1].area_m2, 1e-9);
  EXPECT_EQ(c.storeys[0].observed_m2, 0.0);
  const std::size_t west = count(1, [](double x, double) { return x < 3.0; });
  ASSERT_GT(west, 1000u);
  EXPECT_NEAR(c.storeys[1].observed_m2, 0.01 * static_cast<double>(west), 1e-9);
  EXPECT_NEAR(c.observed_m2, c.storeys[1].observed_m2, 1e-9);
}

TEST_F(StoreyCoverageTest, AWhollyKnownWorldCoversEveryStoreyExactly) {
  world::observeGroundTruth(truth_, truth_.bounds(), map_);
  const Coverage c = CoverageMeter(truth_, floor_, robot_, map_).measure(map_);
  ASSERT_EQ(c.storeys.size(), 2u);
  // Fractions of exactly 1 (metrics.json's schema caps them there).
  EXPECT_EQ(c.storeys[0].observedFraction(), 1.0);
  EXPECT_EQ(c.storeys[1].observedFraction(), 1.0);
  EXPECT_EQ(c.observedFraction(), 1.0);
}

TEST_F(StoreyCoverageTest, DrivingOnTheFloorCoversTheFloorNotTheDeckAbove) {
  CoverageMeter meter(truth_, floor_, robot_, map_);
  // The robot stands on the floor under the deck, off the cell lattice so that no cell centre
  // lies on its footprint's 0.3 m circle. The columns under it hold a cell of each storey.
  meter.markDrivenOver(Vec3(6.02, 5.03, 0.2 + robot_.sensor_height));
  const Coverage c = meter.measure(map_);
  const auto under = [](double x, double y) { return std::hypot(x - 6.02, y - 5.03) < 0.3; };
  ASSERT_EQ(count(0, under), count(1, under));
  ASSERT_GT(count(0, under), 20u);
  EXPECT_NEAR(c.floor_m2, 0.01 * static_cast<double>(count(0, under)), 1e-9);
}

TEST_F(StoreyCoverageTest, ANodeOnTheDeckReachesTheDeckOnly) {
  GraphReachMeter meter(truth_, floor_, robot_.sensor_height, 0.5, 1.0);
  const std::vector<Vec3> nodes = {Vec3(6.05, 5.05, 2.3 + robot_.sensor_height)};
  meter.update(nodes);
  EXPECT_EQ(meter.storeyFraction(0), 0.0);
  const std::size_t disc =
      count(1, [](double x, double y) { return std::hypot(x - 6.05, y - 5.05) <= 1.0; });
  EXPECT_EQ(meter.reachedColumns(), disc);
  EXPECT_NEAR(meter.storeyFraction(1), static_cast<double>(disc) / floor_.storeys[1].cells, 1e-12);
  // The one-shot oracle counts the same cells of every storey.
  EXPECT_NEAR(meter.fraction(), graphReach(truth_, floor_, nodes, robot_.sensor_height, 0.5, 1.0),
              1e-12);
  EXPECT_THROW(meter.storeyFraction(2), std::out_of_range);
}

// DSVP's Unknown Gain counts voxels in a slab of +-0.4 m around the viewpoint's sensor: what is
// unknown on the deck above or the floor below never counts (issue #23).
TEST_F(StoreyCoverageTest, UnknownGainCountsNothingOnAnotherDeck) {
  gain::GainConfig gc;
  gc.method = gain::GainMethod::kUnknown;
  gc.min_effective_gain = 0.0;
  const auto gainAt = [&](const map::OccupancyMap& m, const Vec3& v) {
    gain::UnknownGain g(m, gc);
    g.prepare(gain::GainContext());
    return g.evaluate(v).cells;
  };
  const Vec3 on_floor(6.05, 5.05, 0.2 + robot_.sensor_height);
  const Vec3 on_deck(6.05, 5.05, 2.3 + robot_.sensor_height);
  // The floor's storey known up to the deck's underside (1.97 m), the deck and above unknown.
  map::OccupancyMap below(map::MapConfig(), map_.frameOrigin());
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, -0.5), Vec3(24.5, 10.5, 1.9)}, below);
  EXPECT_EQ(gainAt(below, on_floor), 0);
  EXPECT_GT(gainAt(below, on_deck), 100);  // the same map: the deck's viewpoint sees its unknown
  // The deck's storey known from its slab up, the floor below unknown.
  map::OccupancyMap above(map::MapConfig(), map_.frameOrigin());
  world::observeGroundTruth(truth_, Aabb{Vec3(-0.5, -0.5, 2.0), Vec3(24.5, 10.5, 4.5)}, above);
  EXPECT_EQ(gainAt(above, on_deck), 0);
  EXPECT_GT(gainAt(above, on_floor), 100);
}

// The classifier on the fully known two-deck world: a state under the deck stands on the floor
// (the deck above is a ceiling, never ground), one on the deck stands on the deck, and the floor
// below the deck is never the deck's ground (the search is within a step of the reference).
TEST_F(StoreyCoverageTest, EachStateStandsOnTheGroundOfItsOwnStorey) {
  world::observeGroundTruth(truth_, truth_.bounds(), map_);
  const map::StateClassifier c(map_, robot_);
  const map::StateResult below = c.classifyAt(6.05, 5.05, 0.2);
  EXPECT_EQ(below.state, map::StateClass::kFree) << map::describe(below, robot_);
  EXPECT_NEAR(below.ground_z, map_.groundLevel(0.2), 1e-9);
  const map::StateResult above = c.classifyAt(6.05, 5.05, 2.3);
  EXPECT_EQ(above.state, map::StateClass::kFree) << map::describe(above, robot_);
  EXPECT_NEAR(above.ground_z, map_.groundLevel(2.3), 1e-9);
  // The sensor slab is the node's own: the two sensors are a storey apart.
  EXPECT_GT(above.position.z() - below.position.z(), 1.8);
  // Under the car on the deck the floor is free; on the deck the car is an obstacle.
  EXPECT_EQ(c.classifyAt(10.05, 2.95, 0.2).state, map::StateClass::kFree);
  EXPECT_EQ(c.classifyAt(10.05, 2.95, 2.3).state, map::StateClass::kOccupied);
}

}  // namespace
}  // namespace gg::explore
