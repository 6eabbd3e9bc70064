// The map, sensor and planner on input they were not built around: floors at any height, a
// robot on a ramp and on a platform, real octrees, and worlds far from the origin. Every case
// runs the tool's own planning iteration (PlanSession) with the real OctoMap, FCL, LiDAR and
// ExplorationRRG.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "plan_session.h"
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "gg/common/error.h"
#include "gg/config/world_loader.h"
#include "gg/map/ground_level.h"
#include "gg/world/world_builder.h"

namespace gg {
namespace {

using map::StateClass;
using tools::PlanSession;
using tools::PlanSessionOptions;

// A closed square room of inner half size `half` centred at `c`, floor at `floor_z`.
world::WorldSpec room(double floor_z, const Vec2& c, double half) {
  world::WorldSpec s;
  s.name = "room";
  s.resolution = 0.1;
  const double w = half + 0.1;
  s.bounds.min = Vec3(c.x() - half - 1.0, c.y() - half - 1.0, floor_z - 0.5);
  s.bounds.max = Vec3(c.x() + half + 1.0, c.y() + half + 1.0, floor_z + 3.0);
  s.start = {c.x() + 0.35, c.y() - 0.25, 0.0};
  s.floor_height = floor_z;
  const Vec2 corners[4] = {c + Vec2(-w, -w), c + Vec2(w, -w), c + Vec2(w, w), c + Vec2(-w, w)};
  for (int i = 0; i < 4; ++i)
    s.walls.push_back({corners[i], corners[(i + 1) % 4], 0.2, 2.5, {}, {}});
  // Two pillars, so the graph meets obstacles inside the room as well as its walls.
  s.cylinders.push_back({c + Vec2(2.5, 2.0), 0.4, 2.0, {}});
  s.cylinders.push_back({c + Vec2(-3.0, -1.5), 0.4, 2.0, {}});
  return s;
}

PlanSessionOptions defaults() {
  PlanSessionOptions o;
  o.robot.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;  // the tool's
  o.seed = 7;
  return o;
}

class FloorHeightTest : public ::testing::TestWithParam<double> {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_P(FloorHeightTest, StartIsFreeAfterFootprintAndTheGraphGrows) {
  const double h = GetParam();
  const world::GroundTruth truth = world::buildWorld(room(h, Vec2(0.0, 0.0), 8.0));
  PlanSession s(truth, defaults());
  // The robot stands on the map's quantised ground: the top of the voxel holding the floor.
  const double ground = s.sensor().z() - 0.75;
  EXPECT_NEAR(ground, map::groundLevel(h, 0.3), 1e-9);
  EXPECT_GE(ground, h - 1e-9);
  EXPECT_LT(ground, h + 0.3);
  ASSERT_EQ(s.startState().state, StateClass::kFree)
      << "floor " << h << ": " << map::describe(s.startState(), s.classifier().robot());
  s.plan();
  EXPECT_GE(s.planner().getExplorationTree().nodes.size(), 100u) << "floor " << h;
}

INSTANTIATE_TEST_SUITE_P(EveryFiveCentimetres, FloorHeightTest,
                         ::testing::Values(-0.30, -0.25, -0.20, -0.15, -0.10, -0.05, 0.0, 0.05,
                                           0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
                                           0.55, 0.60, 17.0));

// A ramp from the floor up to a platform: the robot starts half-way up the ramp, and on the
// platform (chosen with a probe height above it).
world::WorldSpec rampWorld() {
  world::WorldSpec s = room(0.0, Vec2(0.0, 0.0), 8.0);
  s.cylinders.clear();
  s.ramps.push_back({Vec2(-4.0, 0.0), Vec2(2.0, 0.0), 3.0, 0.6, {}, {}});
  s.boxes.push_back({Vec3(2.0, -1.5, 0.0), Vec3(6.0, 1.5, 0.6)});
  return s;
}

TEST(RampTest, RobotHalfWayUpARampAndOnAPlatformPlans) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const bool platform : {false, true}) {
    world::WorldSpec spec = rampWorld();
    spec.start = platform ? Pose2{4.0, 0.0, 0.0} : Pose2{-1.0, 0.0, 0.0};
    if (platform) spec.start_probe_z = 1.4;
    const world::GroundTruth truth = world::buildWorld(spec);
    PlanSession s(truth, defaults());
    const double expected = platform ? 0.6 : 0.3;  // the ramp rises 0.6 m over 6 m
    EXPECT_NEAR(s.floor().start_ground_z, expected, 0.11) << (platform ? "platform" : "ramp");
    ASSERT_EQ(s.startState().state, StateClass::kFree)
        << map::describe(s.startState(), s.classifier().robot());
    s.plan();
    const ExplorationTree& tree = s.planner().getExplorationTree();
    EXPECT_GE(tree.nodes.size(), 30u);
    // On the ramp the nodes follow the terrain: their grounds span at least one voxel of height.
    // (From the platform one iteration's graph stays on the platform: the LiDAR 1.35 m up does
    // not see the ramp's surface near its top, and the platform's sides are drops.)
    double lo = 1e9, hi = -1e9;
    for (const TreeNode& n : tree.nodes) {
      lo = std::min(lo, n.position.z());
      hi = std::max(hi, n.position.z());
    }
    if (!platform) {
      EXPECT_GE(hi - lo, 0.3 - 1e-9);
    }
    // The ground truth's reachable floor joins the platform, the ramp and the floor.
    EXPECT_GT(s.floor().reachable_area_m2, 150.0);
  }
}

// Real octrees: the start found on the column's lowest standable surface is free in the robot's
// map after its scans and footprint, and the graph grows.
TEST(RealMapTest, StartsOnTheFloorsOfTheFreiburgMaps) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  struct Case {
    const char* file;
    Pose2 start;
  };
  const Case cases[] = {{"geb079.bt", {-2.0, 0.0, 0.0}}, {"fr_078_tidyup.bt", {-6.0, -4.0, 0.0}}};
  int ran = 0;
  for (const Case& c : cases) {
    const std::string path = std::string(GG_SHARED_DATA_DIR) + "/" + c.file;
    if (!std::filesystem::exists(path)) continue;
    ++ran;
    config::WorldOverrides o;
    o.start = c.start;
    const world::GroundTruth truth = config::loadWorld(path, o);
    PlanSession s(truth, defaults());
    ASSERT_EQ(s.startState().state, StateClass::kFree)
        << c.file << ": " << map::describe(s.startState(), s.classifier().robot());
    EXPECT_NEAR(s.sensor().z() - 0.75, map::groundLevel(s.floor().start_ground_z, 0.3), 1e-9);
    s.plan();
    EXPECT_GE(s.planner().getExplorationTree().nodes.size(), 5u) << c.file;
  }
  if (ran == 0) GTEST_SKIP() << "../shared/data is absent";
}

// Far from the origin: OctoMap's 16-bit keys end at +-9.8 km (0.3 m), so the map works in a
// frame around the world. The same room centred at the origin, at 10 km and at UTM-like
// coordinates gives the same graph, failures and gains.
struct Outcome {
  std::size_t nodes = 0;
  std::size_t failures[4] = {0, 0, 0, 0};
  int best = -1;
  double best_gain = 0.0;
};

Outcome planRoomAt(const Vec2& centre, gain::GainMethod method) {
  const world::GroundTruth truth = world::buildWorld(room(0.0, centre, 5.0));
  PlanSessionOptions options = defaults();
  options.planner.gain.method = method;
  PlanSession s(truth, options);
  EXPECT_EQ(s.startState().state, StateClass::kFree)
      << map::describe(s.startState(), s.classifier().robot());
  s.plan();
  Outcome out;
  const ExplorationTree& tree = s.planner().getExplorationTree();
  out.nodes = tree.nodes.size();
  for (const ExpansionFailure& f : tree.failures) ++out.failures[static_cast<int>(f.label)];
  const gain::RankingResult& r = s.ranker().lastResult();
  out.best = r.best;
  out.best_gain = r.best >= 0 ? r.volumetric_gain[static_cast<std::size_t>(r.best)] : 0.0;
  EXPECT_EQ(s.map().frameOrigin().isZero(), centre.isZero());
  return out;
}

TEST(FarCoordinatesTest, RoomAtTenKilometresAndAtUtmPlansAsAtTheOrigin) {
  for (const gain::GainMethod method : {gain::GainMethod::kGraph, gain::GainMethod::kUnknown}) {
    const Outcome origin = planRoomAt(Vec2(0.0, 0.0), method);
    EXPECT_GT(origin.failures[static_cast<int>(PointLabel::kOccupied)], 0u);
    EXPECT_GT(origin.best_gain, 0.0);
    // Centres on the 3 m frame quantum (0.3 m map), so the shifted frame is the origin's frame.
    for (const Vec2& c : {Vec2(9999.0, 9999.0), Vec2(500001.0, 5000001.0)}) {
      const Outcome far = planRoomAt(c, method);
      EXPECT_EQ(far.nodes, origin.nodes) << c.transpose();
      // Failure positions come from world-frame OMPL states: at 5,000 km a double carries about
      // 1e-9 m, so a sample that lands exactly on a cell face may fall the other way. Counts
      // agree within 2 % (exactly, once records are merged per hull cell).
      for (int l = 1; l < 4; ++l) {
        EXPECT_NEAR(static_cast<double>(far.failures[l]), static_cast<double>(origin.failures[l]),
                    0.02 * static_cast<double>(origin.failures[l]) + 1.0)
            << c.transpose() << " label " << l;
      }
      EXPECT_EQ(far.best, origin.best) << c.transpose();
      EXPECT_NEAR(far.best_gain, origin.best_gain, 1e-6) << c.transpose();
    }
  }
}

TEST(FarCoordinatesTest, WorldBeyondTheKeyRangeEvenInALocalFrameIsAClearError) {
  // 25 km wide: more than OctoMap's +-9.8 km around any frame origin at 0.3 m.
  Aabb box{Vec3(0.0, 0.0, -1.0), Vec3(25000.0, 10.0, 3.0)};
  try {
    map::chooseFrameOrigin(box, map::MapConfig());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("key range"), std::string::npos) << what;
    EXPECT_NE(what.find("25000"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gg
