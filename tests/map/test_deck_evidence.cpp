// The terrain evidence keeps one lowest pass per cell, so on a deck above an observed floor
// every cell was passed over far below. The classifier's drop rule must read a pass that a
// slab separates from the deck's floor as the storey below's (issue 23: the garage's middle
// deck beside its ramp's top read as a drop), and a pass with nothing between as a drop.
#include <vector>

#include <gtest/gtest.h>

#include "gg/map/occupancy_map.h"
#include "gg/map/state_classifier.h"

namespace gg::map {
namespace {

// A platform (a ramp's top) at x in [3, 5) m, solid up to 2.8 m; beyond it, x in [5, 8) m, a
// deck whose floor is at 2.8 m over a mezzanine floor at 1.6 m (within TerrainEvidence::kRebase
// of the deck's sensor, so its passes stay in the evidence: a lower floor farther down is
// dropped from a tile once the deck's sensor reaches it). A sensor under the deck at (6.5, 2,
// 2.35) saw the lower floor (its descending rays passed over the cells under the deck down to
// 1.6 m);
// a sensor on the platform at (4, 2, 3.55) saw the platform's and the deck's floors (the air
// above them is set free up to the sensor's slab, as more scans would). With
// `slab`, the deck's 0.6 m slab below its floor voxel is in the map (as the lower sensor's rising
// beams see it); without, only the floor voxel is (nothing between the lower floor's passes and
// the deck's floor: a pit under a sheet, as far as the map tells).
OccupancyMap deckMap(bool slab) {
  MapConfig c;
  c.keep_occupied = true;
  c.terrain_resolution = 0.1;
  OccupancyMap map(c);
  std::vector<Vec3> below, above;
  for (double x = 5.05; x < 8.0; x += 0.1) {
    for (double y = 1.05; y < 3.0; y += 0.1) below.push_back(Vec3(x, y, 1.6));
  }
  for (double x = 3.05; x < 8.0; x += 0.1) {
    for (double y = 1.05; y < 3.0; y += 0.1) above.push_back(Vec3(x, y, 2.8));
  }
  // Three scans each, so that single returns pass the occupancy threshold.
  for (int i = 0; i < 3; ++i) {
    map.insertScan(below, Vec3(6.5, 2.0, 2.35));
    map.insertScan(above, Vec3(4.0, 2.0, 3.55));
  }
  std::vector<Vec3> solid, air;
  for (double x = 3.15; x < 8.0; x += 0.3) {
    for (double y = 0.15; y < 4.0; y += 0.3) {
      for (double z = 0.15; z < 2.8; z += 0.3) {
        if (x < 5.0 || (slab && z > 2.0)) solid.push_back(Vec3(x, y, z));
      }
      // The air over both floors up to the sensor's slab, as the scans from there see it.
      for (double z = 3.15; z < 4.2; z += 0.3) air.push_back(Vec3(x, y, z));
    }
  }
  map.setCells(solid, CellState::kOccupied);
  map.setCells(air, CellState::kFree);
  return map;
}

RobotConfig robot() {
  RobotConfig r;
  r.unobserved_floor = RobotConfig::UnobservedFloor::kAssumeLevel;
  return r;
}

TEST(DeckEvidenceTest, APassUnderTheDecksSlabIsNoDrop) {
  const OccupancyMap map = deckMap(/*slab=*/true);
  const StateClassifier classifier(map, robot());
  // On the platform, with the deck within the drop clearance of the footprint.
  const StateResult s = classifier.classifyAt(4.8, 2.0, 2.8);
  EXPECT_NE(s.reason, StateReason::kDrop) << describe(s, robot());
  EXPECT_EQ(s.state, StateClass::kFree) << describe(s, robot());
}

TEST(DeckEvidenceTest, APassWithNothingBetweenIsADrop) {
  const OccupancyMap map = deckMap(/*slab=*/false);
  const StateClassifier classifier(map, robot());
  const StateResult s = classifier.classifyAt(4.8, 2.0, 2.8);
  EXPECT_EQ(s.state, StateClass::kOccupied) << describe(s, robot());
  EXPECT_EQ(s.reason, StateReason::kDrop) << describe(s, robot());
}

}  // namespace
}  // namespace gg::map
