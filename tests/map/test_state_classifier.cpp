#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "support/map_builders.h"
#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/map/robot_collision.h"
#include "gg/map/robot_footprint.h"
#include "gg/map/state_classifier.h"

namespace gg::map {
namespace {

// An observed 9 m x 9 m floor with a wall whose face is at x = 3.0 (a cell boundary at 0.3 m),
// a ditch at x in [-2.1, -1.2), a 0.6 m platform at y in [4.2, 6) and unobserved space beyond.
class ClassifierTest : public ::testing::Test {
 protected:
  ClassifierTest() : map_(MapConfig()) {
    test::makeObservedFloor(map_, Vec2(-3.0, -3.0), Vec2(6.0, 6.0));
    test::fillBox(map_, Vec3(3.0, -3.0, 0.0), Vec3(3.6, 6.0, 2.4), CellState::kOccupied);
    test::fillBox(map_, Vec3(-2.1, -3.0, -1.5), Vec3(-1.2, 6.0, 0.0), CellState::kFree);
    test::fillBox(map_, Vec3(-3.0, 4.2, 0.0), Vec3(3.0, 6.0, 0.6), CellState::kOccupied);
    classifier_ = std::make_unique<StateClassifier>(map_, RobotConfig());
  }
  StateClass at(double x, double y) const { return classifier_->classifyAt(x, y, 0.0).state; }

  OccupancyMap map_;
  std::unique_ptr<StateClassifier> classifier_;
};

TEST_F(ClassifierTest, WallAtRadiusMinusAndPlusEpsilon) {
  const double r = RobotConfig().radius;
  EXPECT_EQ(at(3.0 - r - 0.01, 1.35), StateClass::kFree);
  EXPECT_EQ(at(3.0 - r + 0.01, 1.35), StateClass::kOccupied);
  const StateResult s = classifier_->classifyAt(0.0, 0.0, 0.0);
  EXPECT_NEAR(s.ground_z, 0.0, 1e-9);
  EXPECT_NEAR(s.position.z(), 0.75, 1e-9);
}

TEST_F(ClassifierTest, FclBodyCollisionAtRadiusPlusMinusEpsilon) {
  RobotCollision fcl(map_.octree(), RobotConfig(), 0.7);
  const double r = RobotConfig().radius;
  EXPECT_FALSE(fcl.collides(Vec3(3.0 - r - 1e-3, 1.35, 0.4), 0.0));
  EXPECT_TRUE(fcl.collides(Vec3(3.0 - r + 1e-3, 1.35, 0.4), 0.0));
  // The body floats 0.2 m above the floor, so the floor itself never collides.
  EXPECT_FALSE(fcl.collides(Vec3(0.0, 0.0, 0.4), 0.0));
}

TEST_F(ClassifierTest, DitchAndStepAreUntraversableUnknownIsFrontier) {
  EXPECT_EQ(at(-1.65, 0.0), StateClass::kOccupied);  // observed hole: a negative obstacle
  EXPECT_EQ(at(0.0, 4.8), StateClass::kOccupied);    // 0.6 m platform above the step limit
  EXPECT_EQ(at(0.0, 7.5), StateClass::kUnknown);     // never observed
  EXPECT_EQ(at(0.0, 0.0), StateClass::kFree);
}

TEST_F(ClassifierTest, EveryNonFreeStateSaysWhichRuleDecided) {
  const RobotConfig robot;
  // A wall standing on the floor is untraversable terrain under the footprint before it is a
  // body collision (the ground search reaches the step limit, 0.35 m, which the body's lowest
  // voxel shares); an overhang above that reach (a table top at 0.6-0.9 m) hits a taller body.
  const StateResult wall = classifier_->classifyAt(3.0 - robot.radius + 0.01, 1.35, 0.0);
  EXPECT_EQ(wall.state, StateClass::kOccupied);
  RobotConfig tall;
  tall.body_height = 0.6;
  OccupancyMap overhang{MapConfig()};
  test::makeObservedFloor(overhang, Vec2(-3.0, -3.0), Vec2(3.0, 3.0));
  test::fillBox(overhang, Vec3(1.5, -1.2, 0.6), Vec3(2.1, 1.2, 0.9), CellState::kOccupied);
  const StateResult body = StateClassifier(overhang, tall).classifyAt(1.25, 0.15, 0.0);
  EXPECT_EQ(body.reason, StateReason::kBodyCollision) << describe(body, tall);
  EXPECT_NEAR(body.body_center.x(), 1.25, 1e-9);
  EXPECT_NE(describe(body, robot).find("body collision"), std::string::npos);
  const StateResult ditch = classifier_->classifyAt(-1.65, 0.0, 0.0);
  EXPECT_EQ(ditch.reason, StateReason::kDrop);
  EXPECT_NE(describe(ditch, robot).find("drop"), std::string::npos);
  // Straddling the platform's edge: the ground under the footprint spans 0.6 m.
  const StateResult edge = classifier_->classifyAt(0.0, 4.2, 0.0);
  EXPECT_EQ(edge.state, StateClass::kOccupied);
  EXPECT_TRUE(edge.reason == StateReason::kRoughTerrain || edge.reason == StateReason::kStep)
      << toString(edge.reason);
  EXPECT_NE(describe(edge, robot).find("untraversable"), std::string::npos);
  const StateResult unseen = classifier_->classifyAt(0.0, 7.5, 0.0);
  EXPECT_EQ(unseen.state, StateClass::kUnknown);
  EXPECT_NE(describe(unseen, robot).find("unobserved"), std::string::npos);
  EXPECT_EQ(classifier_->classifyAt(0.0, 0.0, 0.0).reason, StateReason::kNone);
}

// The footprint knowledge and the classifier agree at any floor height, not only at multiples of
// the resolution: the start is free right after insertRobotFootprint on an empty map.
TEST(FootprintTest, StartIsFreeAtEveryFloorHeight) {
  RobotConfig robot;
  robot.unobserved_floor = RobotConfig::UnobservedFloor::kFrontier;  // the strict policy
  for (double h = -0.30; h <= 0.60 + 1e-9; h += 0.05) {
    for (const double floor_z : {h, 17.0 + h}) {
      OccupancyMap map{MapConfig()};
      const Vec3 sensor = standingSensorPosition(map, robot, 1.37, -2.21, floor_z);
      insertRobotFootprint(map, robot, sensor);
      const StateResult s = StateClassifier(map, robot).classify(sensor);
      EXPECT_EQ(s.state, StateClass::kFree) << "floor " << floor_z << ": " << describe(s, robot);
      EXPECT_NEAR(s.position.z(), sensor.z(), 1e-9) << "floor " << floor_z;
    }
  }
}

TEST(FrameTest, ShiftedFrameKeepsWorldCoordinatesAtTheInterface) {
  const Vec3 origin(500001.0, 5000001.0, 0.0);
  OccupancyMap map(MapConfig(), origin);
  EXPECT_EQ(map.frameOrigin(), origin);
  const Vec3 p(500003.1, 5000000.2, 0.45);
  map.setCells({p}, CellState::kOccupied);
  EXPECT_EQ(map.cellState(p), CellState::kOccupied);
  EXPECT_EQ(map.cellState(p + Vec3(0.3, 0.0, 0.0)), CellState::kUnknown);
  // The same world point is beyond the key range of a zero frame.
  OccupancyMap zero{MapConfig()};
  EXPECT_FALSE(zero.addressable(p));
  EXPECT_TRUE(map.addressable(p));
  EXPECT_NEAR(frameQuantum(0.3), 3.0, 1e-12);
  EXPECT_NEAR(frameQuantum(0.05), 1.0, 1e-12);
}

// The fast paths are exact: the voxel broad phase only skips FCL where no occupied voxel is
// near, and the per-motion memo only remembers what the octree said. States and motions
// classify identically with and without them, for the cylinder and the box at any yaw.
TEST_F(ClassifierTest, FastPathsNeverChangeAClassification) {
  // A table top above the terrain search's reach, which only the body (0.6 m tall here) meets.
  test::fillBox(map_, Vec3(0.9, 0.9, 0.6), Vec3(1.5, 2.1, 0.9), CellState::kOccupied);
  for (const RobotConfig::Shape shape : {RobotConfig::Shape::kCylinder, RobotConfig::Shape::kBox}) {
    RobotConfig robot;
    robot.shape = shape;
    robot.body_height = 0.6;
    StateClassifier fast(map_, robot), exact(map_, robot);
    exact.setFastPaths(false);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-3.5, 7.0), yaw(-M_PI, M_PI);
    int collisions = 0;
    for (int i = 0; i < 4000; ++i) {
      const double x = u(rng), y = u(rng), a = yaw(rng);
      const StateResult f = fast.classifyAt(x, y, 0.0, a), e = exact.classifyAt(x, y, 0.0, a);
      ASSERT_EQ(f.state, e.state) << x << ", " << y;
      ASSERT_EQ(f.reason, e.reason) << x << ", " << y;
      collisions += e.reason == StateReason::kBodyCollision;
    }
    EXPECT_GT(collisions, 20);  // the body collisions are among the samples
    for (int i = 0; i < 1000; ++i) {
      const Vec3 a(u(rng), u(rng), 0.75), b(u(rng), u(rng), 0.75);
      const double h = yaw(rng);
      const MotionResult f = fast.classifyMotion(a, b, h), e = exact.classifyMotion(a, b, h);
      ASSERT_EQ(f.state, e.state) << a.transpose() << " -> " << b.transpose();
      ASSERT_EQ(f.fraction, e.fraction);
      ASSERT_EQ(f.last_valid, e.last_valid);
      ASSERT_EQ(f.failure_point, e.failure_point);
    }
  }
}

// A solve-wide memo (MemoScope) gives every motion and state the classification of an exact
// classifier, across many motions (the memo fills and starts over), and a scope for another
// map does not leak into this one.
TEST_F(ClassifierTest, MemoScopeNeverChangesAClassification) {
  StateClassifier scoped(map_, RobotConfig()), exact(map_, RobotConfig());
  exact.setFastPaths(false);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.5, 7.0), yaw(-M_PI, M_PI);
  OccupancyMap other(MapConfig{});
  StateClassifier other_classifier(other, RobotConfig());
  for (const bool foreign : {false, true}) {
    const StateClassifier::MemoScope scope(foreign ? other_classifier : scoped);
    for (int i = 0; i < 3000; ++i) {
      const Vec3 a(u(rng), u(rng), 0.75), b(u(rng), u(rng), 0.75);
      const double h = yaw(rng);
      const MotionResult f = scoped.classifyMotion(a, b, h), e = exact.classifyMotion(a, b, h);
      ASSERT_EQ(f.state, e.state) << a.transpose() << " -> " << b.transpose();
      ASSERT_EQ(f.fraction, e.fraction);
      ASSERT_EQ(f.last_valid, e.last_valid);
      const StateResult fs = scoped.classify(a, h), es = exact.classify(a, h);
      ASSERT_EQ(fs.state, es.state) << a.transpose();
      ASSERT_EQ(fs.reason, es.reason) << a.transpose();
    }
  }
}

// Remembered motions (classifyMotion's per-thread memory) stay exact across map writes: after
// an obstacle appears (setCells), a scan carves free space and marks hits (insertScan) and
// voxels are forgotten, every motion asked again gives the classification of an exact
// classifier, including the motions whose outcome the writes changed.
TEST_F(ClassifierTest, RememberedMotionsFollowMapChanges) {
  StateClassifier remembering(map_, RobotConfig()), exact(map_, RobotConfig());
  exact.setFastPaths(false);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-3.5, 7.0), step(-2.0, 2.0), yaw(-M_PI, M_PI);
  std::vector<std::pair<Vec3, Vec3>> motions;
  std::vector<double> yaws;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 a(u(rng), u(rng), 0.75);
    motions.emplace_back(a, a + Vec3(step(rng), step(rng), 0.0));
    yaws.push_back(yaw(rng));
  }
  const auto expectExact = [&](const char* what, std::vector<MotionResult>* out) {
    SCOPED_TRACE(what);
    for (int round = 0; round < 2; ++round) {  // the second round answers from memory
      for (std::size_t i = 0; i < motions.size(); ++i) {
        const auto& [a, b] = motions[i];
        const MotionResult f = remembering.classifyMotion(a, b, yaws[i]);
        const MotionResult e = exact.classifyMotion(a, b, yaws[i]);
        ASSERT_EQ(f.state, e.state) << a.transpose() << " -> " << b.transpose();
        ASSERT_EQ(f.fraction, e.fraction);
        ASSERT_EQ(f.last_valid, e.last_valid);
        ASSERT_EQ(f.failure_point, e.failure_point);
        if (out != nullptr && round == 1) out->push_back(f);
      }
    }
  };
  std::vector<MotionResult> before, after;
  expectExact("initial map", &before);
  test::fillBox(map_, Vec3(0.0, -1.2, 0.3), Vec3(0.9, 0.9, 1.2), CellState::kOccupied);
  std::vector<Vec3> rays;  // a fan over the unobserved space beyond y = 6, with hits at 8 m
  for (int i = 0; i <= 60; ++i) rays.emplace_back(-3.0 + 0.15 * i, 8.0, 0.75);
  map_.insertScan(rays, Vec3(1.5, 3.0, 0.75), /*update_inner=*/false);
  expectExact("after an obstacle and a scan", &after);
  int changed = 0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    changed += before[i].state != after[i].state || before[i].fraction != after[i].fraction;
  }
  EXPECT_GT(changed, 20);  // the writes changed what many motions meet
  std::vector<Vec3> forget;
  for (double x = -2.85; x < 0.0; x += 0.3) forget.emplace_back(x, 1.05, 0.75);
  map_.setCells(forget, CellState::kUnknown);
  expectExact("after forgetting voxels", nullptr);
}

TEST_F(ClassifierTest, WindowGivesOutsideWindow) {
  classifier_->setWindow(Window{Vec2(0.0, 0.0), Vec2(2.0, 2.0)});
  EXPECT_EQ(at(1.9, 0.0), StateClass::kFree);
  EXPECT_EQ(at(2.1, 0.0), StateClass::kOutsideWindow);
}

TEST_F(ClassifierTest, MotionReportsFirstFailingSampleAndClass) {
  const MotionResult m = classifier_->classifyMotion(Vec3(0.0, 1.35, 0.75), Vec3(2.9, 1.35, 0.75));
  EXPECT_EQ(m.state, StateClass::kOccupied);
  EXPECT_GT(m.failure_point.x(), 2.7 - 1e-9);
  EXPECT_LE(m.last_valid.x(), 2.7);
  EXPECT_LT(m.last_valid_fraction, m.fraction);
  const MotionResult u = classifier_->classifyMotion(Vec3(0.0, 1.35, 0.75), Vec3(0.0, 8.0, 0.75));
  EXPECT_EQ(u.state, StateClass::kOccupied);  // the platform comes before unknown space
  const MotionResult f = classifier_->classifyMotion(Vec3(0.0, 0.0, 0.75), Vec3(2.0, 2.0, 0.75));
  EXPECT_EQ(f.state, StateClass::kFree);
  EXPECT_DOUBLE_EQ(f.fraction, 1.0);
}

TEST_F(ClassifierTest, ConcurrentQueriesAgree) {
  std::vector<StateClass> a(2000), b(2000);
  const auto run = [&](std::vector<StateClass>& out) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] = at(-3.0 + 9.0 * (i % 50) / 50.0, -3.0 + 9.0 * (i / 50) / 40.0);
    }
  };
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
}

TEST_F(ClassifierTest, RejectsBadMotionStep) {
  EXPECT_THROW(classifier_->setMotionStep(0.0), ConfigError);
  EXPECT_THROW(classifier_->setMotionStep(std::nan("")), ConfigError);
}

// Exact cylinder versus voxel test over the known occupied cells, the reference for FCL.
bool referenceCollides(const OccupancyMap& map, const RobotConfig& robot, const Vec3& c) {
  const double res = map.resolution(), half = 0.5 * res;
  const double z0 = c.z() - 0.5 * robot.body_height, z1 = c.z() + 0.5 * robot.body_height;
  for (double x = std::floor((c.x() - robot.radius) / res) * res + half;
       x < c.x() + robot.radius + res; x += res) {
    for (double y = std::floor((c.y() - robot.radius) / res) * res + half;
         y < c.y() + robot.radius + res; y += res) {
      for (double z = std::floor(z0 / res) * res + half; z < z1 + res; z += res) {
        if (map.cellState(Vec3(x, y, z)) != CellState::kOccupied) continue;
        if (z + half <= z0 || z - half >= z1) continue;
        const double dx = std::max(0.0, std::abs(c.x() - x) - half);
        const double dy = std::max(0.0, std::abs(c.y() - y) - half);
        if (dx * dx + dy * dy < robot.radius * robot.radius) return true;
      }
    }
  }
  return false;
}

TEST(RobotCollisionTest, FclAgreesWithOctomapAtCellBoundaries) {
  OccupancyMap map{MapConfig()};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(-10, 10);
  std::vector<Vec3> occupied;
  for (int i = 0; i < 60; ++i)
    occupied.emplace_back(0.3 * cell(rng) + 0.15, 0.3 * cell(rng) + 0.15, 0.45);
  map.setCells(occupied, CellState::kOccupied);
  const RobotConfig robot;
  RobotCollision fcl(map.octree(), robot, map.config().occupancy_threshold);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_int_distribution<int> sign(0, 1);
  int compared = 0;
  for (int i = 0; i < 3000; ++i) {
    // Put the body's edge 1 mm inside or outside a cell boundary along x.
    const double boundary = 0.3 * cell(rng);
    const double x =
        boundary + (sign(rng) ? 1.0 : -1.0) * (robot.radius + (sign(rng) ? 1e-3 : -1e-3));
    const Vec3 c(x, pos(rng), 0.4);
    EXPECT_EQ(fcl.collides(c, 0.0), referenceCollides(map, robot, c)) << c.transpose();
    ++compared;
  }
  EXPECT_EQ(compared, 3000);
}

}  // namespace
}  // namespace gg::map

namespace gg::map {
namespace {

TEST(UnobservedFloorTest, FrontierByDefaultLevelWhenAssumed) {
  OccupancyMap m{MapConfig()};
  // Observed air around the sensor, floor never observed.
  test::fillBox(m, Vec3(-3.0, -3.0, 0.0), Vec3(3.0, 3.0, 2.4), CellState::kFree);
  RobotConfig robot;
  EXPECT_EQ(StateClassifier(m, robot).classifyAt(1.0, 1.0, 0.0).state, StateClass::kUnknown);
  robot.unobserved_floor = RobotConfig::UnobservedFloor::kAssumeLevel;
  EXPECT_EQ(StateClassifier(m, robot).classifyAt(1.0, 1.0, 0.0).state, StateClass::kFree);
  // An observed drop is still a negative obstacle under the optimistic policy.
  test::fillBox(m, Vec3(-3.0, -3.0, -1.5), Vec3(0.0, 3.0, 0.0), CellState::kFree);
  EXPECT_EQ(StateClassifier(m, robot).classifyAt(-1.5, 0.0, 0.0).state, StateClass::kOccupied);
}

TEST(UnobservedFloorTest, RobotFootprintMakesItsOwnStateKnown) {
  OccupancyMap m{MapConfig()};
  const RobotConfig robot;
  StateClassifier classifier(m, robot);
  const Vec3 sensor(0.15, 0.15, 0.75);
  EXPECT_EQ(classifier.classify(sensor).state, StateClass::kUnknown);
  insertRobotFootprint(m, robot, sensor);
  EXPECT_EQ(m.cellState(Vec3(0.15, 0.15, -0.15)), CellState::kOccupied);
  EXPECT_EQ(m.cellState(Vec3(0.15, 0.15, 0.45)), CellState::kFree);
  // Cells outside the footprint stay unknown, and the robot's own state is now free.
  EXPECT_EQ(m.cellState(Vec3(1.05, 0.15, 0.45)), CellState::kUnknown);
  EXPECT_EQ(classifier.classify(sensor).state, StateClass::kFree);
}

}  // namespace
}  // namespace gg::map
