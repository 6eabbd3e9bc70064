// The exploration loop's parts on hand-checked cases: the robot's motion limits and its
// ground-truth check, and the global graph's merge, A* and relocation candidates.
#include <algorithm>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "gg/config/world_loader.h"
#include "gg/explore/contact_sensing.h"
#include "gg/explore/explorer.h"
#include "gg/explore/frontiers.h"
#include "gg/explore/global_graph.h"
#include "gg/explore/robot_driver.h"
#include "gg/world/body_check.h"
#include "gg/world/reachability.h"

namespace gg::explore {
namespace {

constexpr double kPi = 3.14159265358979323846;

class RobotDriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    truth_ = config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/unit/box_room.yaml");
    robot_.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;
    floor_ = world::analyzeFloor(truth_, robot_);
  }
  world::GroundTruth truth_;
  map::RobotConfig robot_;
  world::FloorAnalysis floor_;
  LoopConfig loop_;
};

TEST_F(RobotDriverTest, DrivesAtTopSpeedAndStopsOnTheWaypoint) {
  RobotDriver driver(truth_, robot_, loop_);
  RobotPose pose{5.0, 5.0, 0.0, 0.0};
  driver.setPath({Vec3(5.0, 5.0, 0.75), Vec3(8.0, 5.0, 0.75)});
  double distance = 0.0;
  int steps = 0;
  while (driver.step(pose, loop_.control_dt_s, &distance) == StepResult::kMoved) ++steps;
  // 3 m at 2 m/s in 0.05 s steps: 0.1 m per step, 30 steps, ending exactly on the waypoint.
  EXPECT_EQ(steps, 30);
  EXPECT_NEAR(distance, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(pose.x, 8.0);
  EXPECT_DOUBLE_EQ(pose.y, 5.0);
}

TEST_F(RobotDriverTest, TheEdgeBeingDrivenStartsAtThePreviousWaypoint) {
  // The check ahead re-tests the current edge from its start, as the planner tested it.
  RobotDriver driver(truth_, robot_, loop_);
  RobotPose pose{5.0, 5.0, 0.0, 0.0};
  EXPECT_FALSE(driver.edgeStart());
  driver.setPath({Vec3(5.0, 5.0, 0.75), Vec3(6.0, 5.0, 0.75), Vec3(6.0, 7.0, 0.75)});
  EXPECT_FALSE(driver.edgeStart());  // the first waypoint is the robot's own position
  double distance = 0.0;
  ASSERT_EQ(driver.step(pose, loop_.control_dt_s, &distance), StepResult::kMoved);
  ASSERT_EQ(driver.nextIndex(), 1U);
  ASSERT_TRUE(driver.edgeStart());
  EXPECT_EQ(*driver.edgeStart(), Vec3(5.0, 5.0, 0.75));
  while (driver.nextIndex() < 2) driver.step(pose, loop_.control_dt_s, &distance);
  EXPECT_EQ(*driver.edgeStart(), Vec3(6.0, 5.0, 0.75));
  driver.clearPath();
  EXPECT_FALSE(driver.edgeStart());
}

TEST_F(RobotDriverTest, TurnsInPlaceAtTheTurnRateLimitBeforeDriving) {
  RobotDriver driver(truth_, robot_, loop_);
  RobotPose pose{5.0, 5.0, 0.0, 0.0};
  driver.setPath({Vec3(5.0, 8.0, 0.75)});  // straight north: a 90 degree turn first
  double distance = 0.0;
  int turning = 0;
  while (distance == 0.0) {
    ASSERT_EQ(driver.step(pose, loop_.control_dt_s, &distance), StepResult::kMoved);
    if (distance == 0.0) ++turning;
  }
  // 90 deg/s, 4.5 deg per step: 19 steps turn in place, and the 20th snaps the heading onto the
  // waypoint's bearing (exactly north) and advances, so the robot drives the edge itself.
  ASSERT_EQ(loop_.turn_in_place_deg, 0.0);
  EXPECT_EQ(turning, 19);
  EXPECT_DOUBLE_EQ(pose.yaw, kPi / 2.0);
  EXPECT_DOUBLE_EQ(pose.x, 5.0);
}

TEST_F(RobotDriverTest, ABlockedStepIsNotTakenAndIsReported) {
  RobotDriver driver(truth_, robot_, loop_);
  // The wall's inner face is x = 10; the robot's centre cannot come closer than 0.3 m.
  RobotPose pose{9.5, 5.0, 0.0, 0.0};
  driver.setPath({Vec3(11.0, 5.0, 0.75)});
  double distance = 0.0;
  StepResult r = StepResult::kMoved;
  while (r == StepResult::kMoved) r = driver.step(pose, loop_.control_dt_s, &distance);
  EXPECT_EQ(r, StepResult::kBlocked);
  // The body at 9.7 touches the face (allowed); the next step, to 9.8, would overlap it.
  EXPECT_NEAR(pose.x, 9.7, 1e-9);
  EXPECT_TRUE(std::isfinite(driver.standableGround(pose.x, pose.y, pose.ground_z)));
  EXPECT_FALSE(std::isfinite(driver.standableGround(9.75, 5.0, pose.ground_z)));
  // The refusal names its rule (the wall's column under the footprint rises above the step
  // limit); the loop decides by it (a scan's hole is no collision).
  EXPECT_EQ(driver.refusal().kind, world::RefusalKind::kStepOrWall) << driver.refusal().text;
  EXPECT_NE(driver.refusal().text.find("a step or wall"), std::string::npos);
}

TEST(PlanningRobot, SamplesOfTheGrownBodyCoverTheSweptBody) {
  map::RobotConfig robot;  // cylinder, radius 0.3 m
  const double step = 0.15;
  const map::RobotConfig grown = planningRobot(robot, step, 0.0);
  EXPECT_NEAR(grown.radius, std::sqrt(0.09 + 0.075 * 0.075), 1e-12);
  EXPECT_NEAR(planningRobot(robot, step, 0.02).radius, grown.radius + 0.02, 1e-12);
  EXPECT_NEAR(grown.length, robot.length + step, 1e-12);
  // A 1 m motion sampled every 0.15 m (as the classifier does: ceil(length / step) intervals).
  // Points the true body touches between samples lie inside the grown body at some sample,
  // and the true body alone at the samples misses one of them: the corner it grazes.
  const Vec2 a(0.0, 0.0), b(1.0, 0.0);
  const int n = static_cast<int>(std::ceil(1.0 / step));
  bool true_body_misses = false;
  for (double x = -0.4; x <= 1.4; x += 0.01) {
    for (double y = -0.4; y <= 0.4; y += 0.005) {
      const Vec2 p(x, y);
      const double t = std::clamp(p.x(), 0.0, 1.0);
      if ((p - Vec2(t, 0.0)).norm() >= robot.radius) continue;  // not touched by the sweep
      double nearest = 1e9;
      for (int i = 0; i <= n; ++i) nearest = std::min(nearest, (p - (a + (b - a) * i / n)).norm());
      EXPECT_LE(nearest, grown.radius + 1e-12) << x << ", " << y;
      true_body_misses = true_body_misses || nearest > robot.radius;
    }
  }
  EXPECT_TRUE(true_body_misses);
}

TEST(WayBack, RetracesTheVisitedPositionsNewestFirstUntilLongEnough) {
  // Driven east in 0.1 m steps, with a turn in place (a repeated position) at x = 0.3.
  const std::vector<Vec2> visited = {Vec2(0.0, 0.0), Vec2(0.1, 0.0), Vec2(0.2, 0.0), Vec2(0.3, 0.0),
                                     Vec2(0.3, 0.0), Vec2(0.4, 0.0), Vec2(0.5, 0.0)};
  const Vec2 here(0.5, 0.0);
  const std::vector<Vec2> back = wayBack(visited, here, 0.25);
  ASSERT_EQ(back.size(), 3u);  // 0.4, 0.3, 0.2: the first point at least 0.25 m back
  EXPECT_TRUE(back[0].isApprox(Vec2(0.4, 0.0)));
  EXPECT_TRUE(back[1].isApprox(Vec2(0.3, 0.0)));
  EXPECT_TRUE(back[2].isApprox(Vec2(0.2, 0.0)));
  EXPECT_EQ(wayBack(visited, here, 5.0).size(), 5u);  // all of it, the repeat once
  EXPECT_TRUE(wayBack(visited, here, 0.0).empty());
  EXPECT_TRUE(wayBack({}, here, 1.0).empty());
}

TEST(WrapAngle, StaysInMinusPiToPi) {
  EXPECT_NEAR(wrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(-kPi / 2 - 2 * kPi), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
}

ExplorationTree chain(const std::vector<Vec3>& points) {
  ExplorationTree t;
  for (std::size_t i = 0; i < points.size(); ++i) {
    TreeNode n;
    n.position = points[i];
    n.parent = static_cast<int>(i) - 1;
    t.nodes.push_back(n);
  }
  return t;
}

TEST(GlobalGraph, MergesRepeatedNodesAndKeepsEdgesOnce) {
  GlobalGraph g(0.05, 1.0);
  const ExplorationTree a = chain({Vec3(0, 0, 0.75), Vec3(1, 0, 0.75), Vec3(2, 0, 0.75)});
  // The next window re-inserts two seeds (one 1 cm off) and adds a node.
  ExplorationTree b = chain({Vec3(2.01, 0, 0.75), Vec3(1, 0, 0.75), Vec3(1, 1, 0.75)});
  g.merge(a);
  const std::vector<int> ids = g.merge(b);
  EXPECT_EQ(g.nodes().size(), 4u);
  EXPECT_EQ(ids, (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(g.edgeCount(), 3u);  // 0-1, 1-2 (twice given), 1-3
  EXPECT_EQ(g.shortestPath(0, 3), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(g.nearest(Vec3(1.9, 0.1, 0.75)), 2);
  EXPECT_TRUE(g.removeEdge(1, 3));
  EXPECT_TRUE(g.shortestPath(0, 3).empty());
  // Path lengths along the graph: 0-1-2 and 1-3 were merged, 1-3 is removed above.
  const std::vector<double> cost = g.distancesFrom(0);
  EXPECT_DOUBLE_EQ(cost[0], 0.0);
  EXPECT_DOUBLE_EQ(cost[2], 2.0);
  EXPECT_TRUE(std::isinf(cost[3]));
  EXPECT_TRUE(g.distancesFrom(-1).size() == 4u && std::isinf(g.distancesFrom(-1)[0]));
  // The nearest node (x/y, within the height band) that a predicate accepts, nearest first.
  const Vec3 p(1.2, 0.9, 0.75);
  EXPECT_EQ(g.nearestWithin(p, 5.0, 0.5), 3);
  EXPECT_EQ(g.nearestWithin(p, 5.0, 0.5, [](int n) { return n != 3; }), 1);
  EXPECT_EQ(g.nearestWithin(p, 5.0, 0.5, [](int n) { return n == 0; }), 0);
  EXPECT_EQ(g.nearestWithin(p, 0.9, 0.5, [](int n) { return n != 3; }), -1);  // 1 is 0.92 m
  EXPECT_EQ(g.nearestWithin(p + Vec3(0, 0, 1.0), 5.0, 0.5, [](int) { return true; }), -1);
}

// Return home from a deck (issue #23): the path starts at a node of the robot's own deck, not at
// the node straight below it on the deck underneath, which is nearer in 3-D.
TEST(GlobalGraph, TheNearestNodeOnTheRobotsLevelWinsOverOneBelowIt) {
  GlobalGraph g(0.05, 1.0);
  // The floor's chain at sensor height 0.75 and a deck's chain 2.8 m above it.
  g.merge(chain({Vec3(0, 0, 0.75), Vec3(5, 0, 0.75)}));
  g.merge(chain({Vec3(2, 0, 3.55), Vec3(8, 0, 3.55)}));
  const Vec3 robot(5.0, 0.1, 3.55);  // on the deck, 2.8 m above floor node 1, 3 m from node 2
  EXPECT_EQ(g.nearest(robot), 1);    // 3-D: the floor node below
  EXPECT_EQ(g.nearest(robot, 0.6), 2);
  // Nothing on the robot's level: the nearest of all, as without the limit.
  EXPECT_EQ(g.nearest(Vec3(5.0, 0.1, 2.0), 0.6), g.nearest(Vec3(5.0, 0.1, 2.0)));
  EXPECT_EQ(GlobalGraph(0.05, 1.0).nearest(robot, 0.6), -1);
}

TEST(GlobalGraph, ALinkJoinsAnIslandToTheGraph) {
  GlobalGraph g(0.05, 1.0);
  g.merge(chain({Vec3(0, 0, 0.75), Vec3(1, 0, 0.75)}));
  // A window without seeds: its nodes coincide with none of the graph's, so it is an island.
  const std::vector<int> island = g.merge(chain({Vec3(1.5, 0.2, 0.75), Vec3(2.5, 0.2, 0.75)}));
  EXPECT_FALSE(std::isfinite(g.distancesFrom(island[0])[0]));
  g.link(island[0], 1);
  g.link(island[0], 1);  // once
  g.link(1, 1);          // no loop
  EXPECT_EQ(g.edgeCount(), 3u);
  EXPECT_NEAR(g.distancesFrom(island[1])[0], 1.0 + std::hypot(0.5, 0.2) + 1.0, 1e-12);
}

TEST(GlobalGraph, CandidatesAreRefreshedByNewGraphsAndTakenMostRecentFirst) {
  GlobalGraph g(0.05, 1.0);
  const ExplorationTree a =
      chain({Vec3(0, 0, 0.75), Vec3(1, 0, 0.75), Vec3(2, 0, 0.75), Vec3(6, 0, 0.75)});
  ExplorationTree a2 = a;
  a2.nodes[3].parent = 2;
  const std::vector<int> ids = g.merge(a2);
  g.refreshCandidates(a2, ids, {0.0, 0.0, 5.0, 2.0}, /*iteration=*/0);
  ASSERT_EQ(g.candidates().size(), 2u);
  // A later graph around x = 2 rescored its surroundings and found nothing there.
  const ExplorationTree b = chain({Vec3(2, 0, 0.75), Vec3(2.5, 0.5, 0.75)});
  g.refreshCandidates(b, g.merge(b), {0.0, 0.0}, /*iteration=*/1);
  ASSERT_EQ(g.candidates().size(), 1u);
  EXPECT_EQ(g.candidates()[0].node, 3);
  const auto r = g.relocation(/*from=*/0, /*min_distance=*/3.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first.node, 3);
  EXPECT_EQ(r->second, (std::vector<int>{0, 1, 2, 3}));
  // Candidates near the robot are not relocation targets; dropping them leaves none.
  EXPECT_FALSE(g.relocation(/*from=*/3, /*min_distance=*/3.0).has_value());
  EXPECT_TRUE(g.candidates().empty());
}

}  // namespace
}  // namespace gg::explore

namespace gg::explore {
namespace {

// A map whose sensor-height layer is free for x < 5 and unknown beyond, with a wall segment
// (occupied) at y in [6, 7]: the frontiers are the unknown lattice points next to the free part,
// except those next to the wall.
TEST(Frontiers, FindsUnknownNextToFreeAndNotNextToOccupied) {
  map::OccupancyMap map{map::MapConfig()};
  const double z = 0.75;
  std::vector<Vec3> free, wall;
  for (double x = 0.15; x < 5.0; x += 0.3) {
    for (double y = 0.15; y < 10.0; y += 0.3) {
      ((y > 6.0 && y < 7.0 && x > 4.5) ? wall : free).push_back(Vec3(x, y, z));
    }
  }
  map.setCells(free, CellState::kFree);
  map.setCells(wall, CellState::kOccupied);
  Frontiers f(0.8, 3.0);
  f.update(map, Vec3(4.0, 4.8, z), Vec2(6.0, 6.0), /*iteration=*/7);
  int east = 0;
  for (const Frontiers::Frontier& p : f.list()) {
    const Vec3& q = p.position;
    EXPECT_EQ(map.cellState(q), CellState::kUnknown);
    EXPECT_EQ(p.iteration, 7);
    // The unknown voxels east of the free part ([5.1, 5.4) in x), but none beside the wall;
    // the other frontiers lie on the free part's outer edges (x < 0, y < 0, y > 10).
    const bool edge = q.x() < 0.0 || q.y() < 0.0 || q.y() > 9.9;
    if (!edge) {
      EXPECT_GT(q.x(), 5.1) << q.transpose();
      EXPECT_LT(q.x(), 5.4) << q.transpose();
      EXPECT_FALSE(q.y() > 6.0 && q.y() < 6.9) << q.transpose();  // beside the wall voxels
      ++east;
    }
  }
  EXPECT_GE(east, 6);  // the 0.8 m lattice cells along x = 5.25, y in [0, 10], minus the wall
  // Once the unknown part is observed, re-validation drops every frontier.
  std::vector<Vec3> rest;
  for (double x = 5.05; x < 12.0; x += 0.3) {
    for (double y = 0.15; y < 10.0; y += 0.3) rest.push_back(Vec3(x, y, z));
  }
  Frontiers g = f;
  map.setCells(rest, CellState::kFree);
  g.update(map, Vec3(4.0, 4.8, z), Vec2(6.0, 6.0), 8);
  for (const Frontiers::Frontier& p : g.list()) {
    const Vec3& q = p.position;
    EXPECT_TRUE(q.x() < 0.0 || q.y() < 0.0 || q.y() > 9.9 || q.x() > 11.9) << q.transpose();
  }
  // DSVP's filters for a relocation target: company within 5 m, and the view from a node.
  ASSERT_FALSE(f.list().empty());
  const Vec3 q = f.list().front().position;
  EXPECT_GE(f.neighbours(q.head<2>(), 5.0), 1u);
  EXPECT_EQ(f.neighbours(q.head<2>(), 0.1), 0u);  // not counting itself
  EXPECT_TRUE(Frontiers::visible(map, Vec3(4.0, 2.0, z), Vec3(5.25, 2.0, z)));
  EXPECT_FALSE(Frontiers::visible(map, Vec3(4.0, 5.0, z), Vec3(5.25, 8.0, z)));  // wall between
  // Cleaning gives up on the frontiers near a point for good.
  const std::size_t before = f.size();
  f.clean(Vec3(5.2, 1.0, z));
  EXPECT_LT(f.size(), before);
  for (const Frontiers::Frontier& p : f.list()) {
    EXPECT_GT((p.position.head<2>() - Vec2(5.2, 1.0)).norm(), 3.0);
  }
}

// A refused step reports the truth's obstacle cells the body would meet (above the ground
// clearance, up to the body's top, inside the footprint disc) and the free cells of a pit below
// the ground; nothing below the clearance, nothing outside the disc.
TEST(Frontiers, ClustersLinkFrontiersWithinTheLinkDistance) {
  std::vector<Frontiers::Frontier> f;
  for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(10.0, 0.0), Vec2(1.0, 0.0), Vec2(2.0, 0.5),
                        Vec2(11.1, 0.0), Vec2(5.0, 5.0)}) {
    f.push_back(Frontiers::Frontier{Vec3(p.x(), p.y(), 0.75), 0});
  }
  const std::vector<std::vector<int>> c = Frontiers::clusters(f, 1.2);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], (std::vector<int>{0, 2, 3}));  // a chain: 0-2 1.0 m, 2-3 1.12 m apart
  EXPECT_EQ(c[1], (std::vector<int>{1, 4}));
  EXPECT_EQ(c[2], (std::vector<int>{5}));
  EXPECT_TRUE(Frontiers::clusters({}, 1.2).empty());
}

TEST(ContactSensing, ReportsWhatTheBodyAndWheelsWouldMeet) {
  world::DenseGrid g(0.1, Vec3(-2, -2, -1), Vec3(3, 2, 2), CellState::kFree);
  const auto set = [&g](const Vec3& lo, const Vec3& hi, CellState s) {
    for (double z = lo.z() + 0.05; z < hi.z(); z += 0.1)
      for (double y = lo.y() + 0.05; y < hi.y(); y += 0.1)
        for (double x = lo.x() + 0.05; x < hi.x(); x += 0.1) g.set(*g.localIndex(Vec3(x, y, z)), s);
  };
  set(Vec3(-2, -2, -1), Vec3(3, 2, 0), CellState::kOccupied);           // the floor, ground at 0
  set(Vec3(1.0, -2, 0.5), Vec3(1.1, 2, 0.6), CellState::kOccupied);     // a thin rail at 0.5 m
  set(Vec3(0.9, 0.1, 0.1), Vec3(1.0, 0.2, 0.2), CellState::kOccupied);  // below the clearance
  set(Vec3(-1.0, -2, -0.3), Vec3(-0.5, 2, 0), CellState::kFree);        // a pit
  map::RobotConfig robot;  // cylinder r 0.3, clearance 0.2, body 0.4, step 0.2
  const Contact rail = senseContact(g, robot, 0.0, 0.3, Vec2(1.05, 0.0));
  ASSERT_FALSE(rail.occupied.empty());
  EXPECT_TRUE(rail.free.empty());
  bool centre = false;
  for (const Vec3& c : rail.occupied) {
    EXPECT_NEAR(c.x(), 1.05, 1e-9);  // only the rail
    EXPECT_NEAR(c.z(), 0.55, 1e-9);
    EXPECT_LE(std::abs(c.y()), robot.footprintRadius() + 0.05 + 1e-9);
    centre = centre || std::abs(c.y() - 0.05) < 1e-9;
  }
  EXPECT_TRUE(centre);
  // In front of the pit: its free cells, from the ground down to max_step + one map voxel.
  const Contact pit = senseContact(g, robot, 0.0, 0.3, Vec2(-0.75, 0.0));
  EXPECT_TRUE(pit.occupied.empty());
  ASSERT_FALSE(pit.free.empty());
  for (const Vec3& c : pit.free) {
    EXPECT_LT(c.z(), 0.0);
    EXPECT_GE(c.z(), -0.3);
    EXPECT_LE((c.head<2>() - Vec2(-0.75, 0.0)).norm(), robot.footprintRadius() + 0.05 + 1e-9);
  }
  // Open floor: nothing to report.
  const Contact open = senseContact(g, robot, 0.0, 0.3, Vec2(2.2, 0.0));
  EXPECT_TRUE(open.occupied.empty() && open.free.empty());
  // A post whose cell [2.4, 2.5) x [0.2, 0.3) the disc at (2.2, 0) overlaps only at its corner
  // (0.283 m from the centre; the cell's centre lies 0.354 m away, beyond r + res/2): the body
  // check refuses the pose, and the contact reports the post.
  set(Vec3(2.4, 0.2, 0.3), Vec3(2.5, 0.3, 0.5), CellState::kOccupied);
  const Vec2 at(2.2, 0.0);
  const world::BodyCheck body(g, robot, world::UnknownCells::kOpaque);
  world::Refusal why;
  EXPECT_TRUE(std::isnan(body.groundAt(at.x(), at.y(), 0.0, &why)));
  EXPECT_EQ(why.kind, world::RefusalKind::kBodyCollision) << why.text;
  const Contact corner = senseContact(g, robot, 0.0, 0.3, at);
  ASSERT_EQ(corner.occupied.size(), 2U);
  for (const Vec3& c : corner.occupied) {
    EXPECT_NEAR(c.x(), 2.45, 1e-9);
    EXPECT_NEAR(c.y(), 0.25, 1e-9);
  }
}

// The repeated-refusal rule on hand-checked positions: nothing for a first refusal, a block at
// body height straight ahead for a second one within a map voxel, nothing for a second one
// farther away or at the robot's own position.
TEST(ContactSensing, RepeatedRefusalBlocksTheWayAhead) {
  map::RobotConfig robot;  // footprint radius 0.3, clearance 0.2, body 0.4
  const double res = 0.3;
  const Vec2 from(10.0, -4.0), at(10.0, -3.7);  // a step north
  std::vector<Vec2> earlier;
  EXPECT_FALSE(repeatedRefusalBlock(earlier, from, at, 0.17, robot, res));
  earlier.push_back(Vec2(10.2, -3.6));  // 0.22 m from `at`: within one voxel
  const std::optional<Vec3> block = repeatedRefusalBlock(earlier, from, at, 0.17, robot, res);
  ASSERT_TRUE(block);
  // 0.3 + 1.5 * 0.3 = 0.75 m north of the robot, at 0.17 + 0.2 + 0.2 = 0.57 m.
  EXPECT_NEAR(block->x(), 10.0, 1e-12);
  EXPECT_NEAR(block->y(), -4.0 + robot.footprintRadius() + 0.45, 1e-12);
  EXPECT_NEAR(block->z(), 0.17 + robot.ground_clearance + 0.5 * robot.body_height, 1e-12);
  EXPECT_FALSE(repeatedRefusalBlock({Vec2(10.0, -3.3)}, from, at, 0.17, robot, res));  // 0.4 m
  EXPECT_FALSE(repeatedRefusalBlock({from}, from, from, 0.17, robot, res));
  // The block a drop places at once is the same point, with no earlier refusal needed.
  const std::optional<Vec3> ahead = blockAhead(from, at, 0.17, robot, res);
  ASSERT_TRUE(ahead);
  EXPECT_TRUE(ahead->isApprox(*block));
  EXPECT_FALSE(blockAhead(from, from, 0.17, robot, res));
}

}  // namespace
}  // namespace gg::explore
