// ReachPlanner: goal-directed plans on the robot's map through doors that the exploration
// graph's node spacing rarely crosses, their determinism, and their refusals.
#include <cmath>

#include "support/map_builders.h"
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "gg/common/error.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/reach_planner.h"

namespace gg::planners {
namespace {

// A 3.3 m x 3 m room (x in [-3.0, 0.3), y in [-1.5, 1.5)) on an observed floor, walls 0.3 m
// thick, whose only exit is a door of three free voxels (0.9 m) in its east wall: with `corner`
// the door lies flush against the room's north wall (y in [0.6, 1.5)), else mid-wall (y in
// [-0.6, 0.3)). The floor's top is asked at 0.37 m, off the voxel grid's boundaries (the map
// quantises it to a voxel top).
struct DoorRoom {
  explicit DoorRoom(bool corner) : map(map::MapConfig()) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const double res = map.resolution();
    test::fillBox(map, Vec3(-9.0, -9.0, kFloor - res), Vec3(9.0, 9.0, kFloor),
                  CellState::kOccupied);
    test::fillBox(map, Vec3(-9.0, -9.0, kFloor), Vec3(9.0, 9.0, kFloor + 2.4), CellState::kFree);
    door_lo = corner ? 0.6 : -0.6;
    door_hi = door_lo + 0.9;
    const double lo = door_lo, hi = door_hi;
    test::fillBox(map, Vec3(0.3, -1.8, kFloor), Vec3(0.6, lo, kFloor + 2.4), CellState::kOccupied);
    test::fillBox(map, Vec3(0.3, hi, kFloor), Vec3(0.6, 1.8, kFloor + 2.4), CellState::kOccupied);
    test::fillBox(map, Vec3(-3.3, -1.8, kFloor), Vec3(0.6, -1.5, kFloor + 2.4),
                  CellState::kOccupied);
    test::fillBox(map, Vec3(-3.3, 1.5, kFloor), Vec3(0.6, 1.8, kFloor + 2.4), CellState::kOccupied);
    test::fillBox(map, Vec3(-3.3, -1.8, kFloor), Vec3(-3.0, 1.8, kFloor + 2.4),
                  CellState::kOccupied);
    classifier = std::make_shared<map::StateClassifier>(map, map::RobotConfig());
  }
  // The sensor position of the robot standing at (x, y), at the map's ground.
  Vec3 sensorAt(double x, double y) const { return classifier->classifyAt(x, y, kFloor).position; }
  static constexpr double kFloor = 0.37;
  double door_lo = 0.0, door_hi = 0.0;  // the door's span in y
  map::OccupancyMap map;
  std::shared_ptr<map::StateClassifier> classifier;
  Aabb bounds{Vec3(-9.0, -9.0, -1.0), Vec3(9.0, 9.0, 3.0)};
};

// Every leg of a path is a free motion in the map, and the path ends in the goal disc.
void expectValidWay(const DoorRoom& room, const ReachPlan& plan, const Vec3& from,
                    const Vec3& target, double radius) {
  ASSERT_EQ(plan.status, ReachPlan::Status::kReached);
  ASSERT_GE(plan.path.size(), 2U);
  EXPECT_LT((plan.path.front() - from).head<2>().norm(), 1e-9);
  EXPECT_LE((plan.path.back() - target).head<2>().norm(), radius + 1e-9);
  for (std::size_t i = 1; i < plan.path.size(); ++i) {
    EXPECT_EQ(room.classifier->classifyMotion(plan.path[i - 1], plan.path[i]).state,
              map::StateClass::kFree)
        << "leg " << i;
    // Each waypoint stands at its own ground (the floor is level).
    EXPECT_NEAR(plan.path[i].z(), from.z(), 1e-9);
  }
}

TEST(ReachPlannerTest, FindsTheWayThroughANarrowDoorMidWallAndInACorner) {
  for (const bool corner : {false, true}) {
    DoorRoom room(corner);
    ReachPlanner planner(room.classifier, room.bounds, ReachPlannerConfig(), 3);
    const Vec3 from = room.sensorAt(-1.5, 0.0);
    const Vec3 target = room.sensorAt(3.0, corner ? 1.0 : -0.2);
    int found = 0;
    for (int k = 0; k < 5; ++k) {
      const ReachPlan plan = planner.plan(from, target, 1.0, 0.5);
      if (plan.status != ReachPlan::Status::kReached) continue;
      ++found;
      expectValidWay(room, plan, from, target, 1.0);
      // The way leaves the room through its door: it crosses the wall's middle (x = 0.45)
      // once, between the door's jambs.
      int crossings = 0;
      for (std::size_t i = 1; i < plan.path.size(); ++i) {
        const Vec3& a = plan.path[i - 1];
        const Vec3& b = plan.path[i];
        if ((a.x() - 0.45) * (b.x() - 0.45) >= 0.0) continue;
        const double y = a.y() + (b.y() - a.y()) * (0.45 - a.x()) / (b.x() - a.x());
        EXPECT_GT(y, room.door_lo + 0.3);
        EXPECT_LT(y, room.door_hi - 0.3);
        ++crossings;
      }
      const bool through = crossings == 1;
      EXPECT_TRUE(through);
    }
    EXPECT_EQ(found, 5) << (corner ? "corner door" : "mid-wall door");
  }
}

TEST(ReachPlannerTest, SameSeedSameWays) {
  DoorRoom room(true);
  ReachPlanner a(room.classifier, room.bounds, ReachPlannerConfig(), 7);
  ReachPlanner b(room.classifier, room.bounds, ReachPlannerConfig(), 7);
  for (int k = 0; k < 3; ++k) {
    const ReachPlan pa = a.plan(room.sensorAt(-1.5, 0.0), room.sensorAt(3.0, 1.0), 1.0, 0.5);
    const ReachPlan pb = b.plan(room.sensorAt(-1.5, 0.0), room.sensorAt(3.0, 1.0), 1.0, 0.5);
    ASSERT_EQ(pa.status, ReachPlan::Status::kReached);
    ASSERT_EQ(pb.status, ReachPlan::Status::kReached);
    ASSERT_EQ(pa.path.size(), pb.path.size());
    for (std::size_t i = 0; i < pa.path.size(); ++i) EXPECT_EQ(pa.path[i], pb.path[i]);
    EXPECT_EQ(pa.attempts, pb.attempts);
  }
}

// A target 1.5 m above the floor (a deck the map does not hold) is on no storey a way can end
// on: the planner's nodes keep the heights it sampled, the way's end is checked on its ground.
TEST(ReachPlannerTest, AWayEndsOnTheTargetsStoreyOnly) {
  DoorRoom room(false);
  ReachPlanner planner(room.classifier, room.bounds, ReachPlannerConfig(), 3);
  const Vec3 from = room.sensorAt(-1.5, 0.0);
  const Vec3 level = room.sensorAt(3.0, -0.2);
  ASSERT_EQ(planner.plan(from, level, 1.0, 0.5).status, ReachPlan::Status::kReached);
  const ReachPlan above = planner.plan(from, level + Vec3(0.0, 0.0, 1.5), 1.0, 0.5);
  EXPECT_EQ(above.status, ReachPlan::Status::kNotFound);
  EXPECT_TRUE(above.path.empty());
}

TEST(ReachPlannerTest, AClosedRoomGivesNoWayAndABadStartIsNamed) {
  DoorRoom room(false);
  // Close the door: the same target is out of reach, and the attempts bound the search.
  test::fillBox(room.map, Vec3(0.3, -0.6, DoorRoom::kFloor), Vec3(0.6, 0.3, DoorRoom::kFloor + 2.4),
                CellState::kOccupied);
  ReachPlannerConfig c;
  c.max_attempts = 1500;
  ReachPlanner planner(room.classifier, room.bounds, c, 3);
  const ReachPlan shut = planner.plan(room.sensorAt(-1.5, 0.0), room.sensorAt(3.0, 0.0), 1.0, 0.5);
  EXPECT_EQ(shut.status, ReachPlan::Status::kNotFound);
  EXPECT_TRUE(shut.path.empty());
  EXPECT_EQ(shut.attempts, 1500);
  // A start inside the wall.
  const ReachPlan wall = planner.plan(room.sensorAt(0.45, 0.0), room.sensorAt(3.0, 0.0), 1.0, 0.5);
  EXPECT_EQ(wall.status, ReachPlan::Status::kInvalidStart);
  ReachPlannerConfig bad;
  bad.margin_m = 0.0;
  EXPECT_THROW(ReachPlanner(room.classifier, room.bounds, bad, 1), ConfigError);
  bad = ReachPlannerConfig();
  bad.max_attempts = 0;
  EXPECT_THROW(ReachPlanner(room.classifier, room.bounds, bad, 1), ConfigError);
  bad = ReachPlannerConfig();
  bad.goal_bias = 1.5;
  EXPECT_THROW(ReachPlanner(room.classifier, room.bounds, bad, 1), ConfigError);
}

}  // namespace
}  // namespace gg::planners
