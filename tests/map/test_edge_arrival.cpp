// A motion follows the terrain from its start, so between two states at one x/y on two decks it
// never leaves the deck it starts on: classifyMotion calls the motion from a node on the upper
// deck to a node on the floor below it free (issue 23: the garage's global graph held such an
// edge, the path drove the robot along the middle deck into a parked car whose side the floor
// below does not have). classifyEdge asks that the robot arrive on the end state's own ground.
#include <vector>

#include <gtest/gtest.h>

#include "gg/map/occupancy_map.h"
#include "gg/map/state_classifier.h"

namespace gg::map {
namespace {

constexpr double kDeckTop = 2.7;  // the upper deck's floor, on a voxel boundary

// A floor at 0 m and, over it, a deck whose slab fills [2.1, 2.7) m, across x in [0, 6) m and
// y in [0, 4) m; the air over both floors is observed free (2.1 m of headroom below the deck).
OccupancyMap twoDeckMap() {
  MapConfig c;
  c.keep_occupied = true;
  OccupancyMap map(c);
  std::vector<Vec3> solid, air;
  for (double x = 0.15; x < 6.0; x += 0.3) {
    for (double y = 0.15; y < 4.0; y += 0.3) {
      solid.push_back(Vec3(x, y, -0.15));
      for (double z = 2.25; z < kDeckTop; z += 0.3) solid.push_back(Vec3(x, y, z));
      for (double z = 0.15; z < 2.1; z += 0.3) air.push_back(Vec3(x, y, z));
      for (double z = kDeckTop + 0.15; z < 4.5; z += 0.3) air.push_back(Vec3(x, y, z));
    }
  }
  map.setCells(solid, CellState::kOccupied);
  map.setCells(air, CellState::kFree);
  return map;
}

class EdgeArrivalTest : public ::testing::Test {
 protected:
  EdgeArrivalTest() : map_(twoDeckMap()), classifier_(map_, RobotConfig()) {}

  // The state at (x, 2) on the floor whose ground is nearest `ground`, as the planner makes it.
  Vec3 node(double x, double ground) const {
    const StateResult s = classifier_.classifyAt(x, 2.0, ground);
    EXPECT_EQ(s.state, StateClass::kFree) << describe(s, classifier_.robot());
    return s.position;
  }

  OccupancyMap map_;
  StateClassifier classifier_;
};

TEST_F(EdgeArrivalTest, TheTwoDecksAreTwoGrounds) {
  EXPECT_NEAR(node(2.0, 0.0).z(), 0.75, 1e-9);
  EXPECT_NEAR(node(2.0, kDeckTop).z(), kDeckTop + 0.75, 1e-9);
}

TEST_F(EdgeArrivalTest, AMotionToTheFloorBelowStaysOnTheDeck) {
  const Vec3 upper = node(2.0, kDeckTop), lower = node(3.0, 0.0);
  // What the terrain-following check alone says: the deck is free all the way.
  const MotionResult m = classifier_.classifyMotion(upper, lower);
  EXPECT_EQ(m.state, StateClass::kFree);
  EXPECT_NEAR(m.last_valid.z(), upper.z(), 1e-9);
  // The edge does not arrive where it claims to, down or up.
  const MotionResult down = classifier_.classifyEdge(upper, lower);
  EXPECT_EQ(down.state, StateClass::kOccupied);
  EXPECT_DOUBLE_EQ(down.fraction, 1.0);
  EXPECT_NEAR(down.failure_point.z(), upper.z(), 1e-9);
  EXPECT_EQ(classifier_.classifyEdge(node(3.0, 0.0), node(2.0, kDeckTop)).state,
            StateClass::kOccupied);
}

TEST_F(EdgeArrivalTest, AnEdgeOnOneDeckArrives) {
  EXPECT_EQ(classifier_.classifyEdge(node(2.0, kDeckTop), node(4.0, kDeckTop)).state,
            StateClass::kFree);
  EXPECT_EQ(classifier_.classifyEdge(node(2.0, 0.0), node(4.0, 0.0)).state, StateClass::kFree);
  // Within the tolerance: an end state whose height is off by less than a step plus half a
  // voxel still names the surface the robot arrives on; one farther off does not.
  const Vec3 a = node(2.0, 0.0), b = node(4.0, 0.0);
  const double tol = classifier_.edgeTolerance();
  EXPECT_EQ(classifier_.classifyEdge(a, b + Vec3(0, 0, 0.9 * tol)).state, StateClass::kFree);
  EXPECT_EQ(classifier_.classifyEdge(a, b + Vec3(0, 0, 1.1 * tol)).state, StateClass::kOccupied);
}

}  // namespace
}  // namespace gg::map
