// The exploration loop end to end on a small world at an odd floor height: it completes, covers
// the world without collisions, is deterministic, and stops when asked.
#include <algorithm>
#include <atomic>
#include <optional>

#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/config/explore_loader.h"
#include "gg/explore/explorer.h"

namespace gg::explore {
namespace {

const std::string kRun = std::string(GG_TESTS_DATA_DIR) + "/explore_two_rooms_run.yaml";

struct Loaded {
  world::GroundTruth truth;
  ExploreConfig config;
};

Loaded load(gain::GainMethod method, const std::string& run = kRun) {
  const config::ExploreFile file = config::loadExploreFile(run);
  Loaded l{config::loadWorld(file.world, file.overrides), file.config};
  l.config.gain.method = method;
  return l;
}

// The office world (24 rooms, 0.9 m doors) with its shipped exploration config.
Loaded office(gain::GainMethod method, unsigned seed) {
  Loaded l = load(method, std::string(GG_CONFIGS_DIR) + "/explore/office.yaml");
  l.config.seed = seed;
  return l;
}

class ExplorerMethods : public ::testing::TestWithParam<gain::GainMethod> {};

TEST_P(ExplorerMethods, ExploresTheTwoRoomsCompletelyWithoutCollisions) {
  const Loaded l = load(GetParam());
  Explorer explorer(l.truth, l.config);
  const ExploreResult r = explorer.run();
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.termination, Termination::kNoCandidates);
  EXPECT_GE(r.coverage.observedFraction(), 0.99);
  EXPECT_GE(r.graph_reach, 0.9);
  EXPECT_TRUE(r.collisions.empty());
  // The second room is seen only by driving through the door (x = 6).
  double max_x = 0.0;
  for (const TrajectorySample& s : r.trajectory) max_x = std::max(max_x, s.sensor.x());
  EXPECT_GT(max_x, 5.0);
  // The robot stands on the floor at 1.37 m: its sensor is one map voxel's quantisation above
  // floor + 0.75 at most.
  for (const TrajectorySample& s : r.trajectory) {
    ASSERT_GE(s.sensor.z(), 1.37 + 0.75 - 1e-9);
    ASSERT_LE(s.sensor.z(), 1.37 + 0.75 + 0.3 + 1e-9);
  }
  ASSERT_FALSE(r.coverage_samples.empty());
  EXPECT_TRUE(r.time_to_95_s.has_value());
  EXPECT_LE(*r.time_to_95_s, r.sim_time_s);
  // Graph reach over time: it never falls (the global graph only gains nodes), it ends at the
  // final graph's reach, and its 95 % and 99 % times are those of its samples.
  double previous = 0.0;
  std::optional<double> first_95;
  for (const CoverageSample& c : r.coverage_samples) {
    EXPECT_GE(c.graph_reach, previous) << "t = " << c.t_s;
    previous = c.graph_reach;
    if (!first_95 && c.graph_reach >= 0.95) first_95 = c.t_s;
  }
  EXPECT_DOUBLE_EQ(r.coverage_samples.back().graph_reach, r.graph_reach);
  EXPECT_DOUBLE_EQ(r.graph_reach, explorer.graphReach());  // the one-shot oracle
  EXPECT_EQ(r.reach_time_to_95_s, first_95);
  EXPECT_EQ(r.reach_time_to_99_s.has_value(), r.graph_reach >= 0.99);
  if (r.reach_time_to_99_s) {
    EXPECT_LE(*r.reach_time_to_99_s, r.sim_time_s);
  }
}

INSTANTIATE_TEST_SUITE_P(BothGains, ExplorerMethods,
                         ::testing::Values(gain::GainMethod::kGraph, gain::GainMethod::kUnknown));

// Issue #22: a start room whose only exit is a standard 0.9 m door in its corner, at the shipped
// exploration settings (ExploreConfig's defaults: the 0.3 m map with the exact footprint). The
// voxels alone close the door to the 0.6 m body, and the robot never leaves the start room.
TEST_P(ExplorerMethods, LeavesAStartRoomThroughAStandardDoorInItsCorner) {
  const world::GroundTruth truth =
      config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/unit/corner_door.yaml");
  ExploreConfig c;
  c.gain.method = GetParam();
  ASSERT_TRUE(c.map.exact_footprint);  // the default
  ASSERT_DOUBLE_EQ(c.map.resolution, 0.3);
  const ExploreResult r = Explorer(truth, c).run();
  EXPECT_EQ(r.termination, Termination::kNoCandidates);
  EXPECT_GE(r.coverage.observedFraction(), 0.99);
  EXPECT_GE(r.graph_reach, 0.99);
  EXPECT_TRUE(r.collisions.empty());
  // An ending states what was left: every cluster given up names its reason.
  for (const GivenUpFrontier& g : r.given_up_frontiers) {
    EXPECT_TRUE(g.reason == "no_graph_node_within_reach" || g.reason == "not_seen_from_the_graph" ||
                g.reason == "stopped_short_twice" || g.reason == "refused_by_ground_truth" ||
                g.reason == "no_viewpoint_here")
        << g.reason;
    EXPECT_LE(g.t_s, r.sim_time_s);
  }
  c.map.exact_footprint = false;
  const ExploreResult voxels = Explorer(truth, c).run();
  EXPECT_LT(voxels.coverage.observedFraction(), 0.5);
  EXPECT_LT(voxels.graph_reach, 0.5);
}

// Issue #22, section 2: the office's south-east room, whose 0.9 m door lies in its corner by the
// east wall, seen from the corridor only through a wedge beside that wall. Unknown Gain, seed 3:
// its local graph offers no viewpoint there, and without the frontier approach the global stage
// gave the room's frontiers up and the run ended at 97.8 %. With it, the robot drives to the
// local graph's node that sees the frontier, once, and explores the room.
TEST(Explorer, AFrontierTheLocalGraphSeesIsApproachedBeforeItIsGivenUp) {
  Loaded l = office(gain::GainMethod::kUnknown, 3);
  const world::GroundTruth& truth = l.truth;
  ExploreConfig& c = l.config;
  ASSERT_TRUE(c.loop.frontier_approach);  // the default
  const ExploreResult on = Explorer(truth, c).run();
  int approaches = 0;
  for (const IterationRecord& it : on.iterations) {
    approaches += it.outcome == Outcome::kFrontierApproach;
  }
  EXPECT_GT(approaches, 0);
  EXPECT_GE(on.coverage.observedFraction(), 0.99);
  EXPECT_TRUE(on.collisions.empty());
  // Without the approach, and without the reach plan, which finds the way to the room as well.
  c.loop.frontier_approach = false;
  c.loop.reach_plan = false;
  const ExploreResult off = Explorer(truth, c).run();
  EXPECT_LT(off.coverage.observedFraction(), 0.99);
  EXPECT_EQ(off.termination, Termination::kNoCandidates);
}

// Issue #22, section 2: in the office world, seed 4, no exploration graph lined a node up with
// the start office's 0.9 m door (0.8 m node spacing, 0.8-1.0 m extensions), and both gains
// gave up the corridor's frontiers seen through the door and ended at 3.4 %. The reach plan
// finds the way through the door on the robot's map, and the run explores the building.
TEST(Explorer, AWayToAFrontierTheGraphDidNotGetToIsPlannedBeforeItIsGivenUp) {
  Loaded l = office(gain::GainMethod::kUnknown, 4);
  const world::GroundTruth& truth = l.truth;
  ExploreConfig& c = l.config;
  ASSERT_TRUE(c.loop.reach_plan);  // the default
  const ExploreResult on = Explorer(truth, c).run();
  int reaches = 0;
  for (const IterationRecord& it : on.iterations) reaches += it.outcome == Outcome::kReachPlan;
  EXPECT_GT(reaches, 0);
  EXPECT_GE(on.reach_plans_found, reaches);
  EXPECT_GE(on.reach_plans, on.reach_plans_found);
  EXPECT_GE(on.coverage.observedFraction(), 0.99);
  EXPECT_TRUE(on.collisions.empty());
  c.loop.reach_plan = false;
  const ExploreResult off = Explorer(truth, c).run();
  EXPECT_LT(off.coverage.observedFraction(), 0.1);
  EXPECT_EQ(off.termination, Termination::kNoCandidates);
  EXPECT_EQ(off.reach_plans, 0);
}

// Issue #23: a ramp climb in the loop. The garage's first ramp, seen from the ground floor only
// in the rings its rising beams draw, holds no sensor-height frontier and no gain; with the
// floor edges (LoopConfig::floor_frontiers, on in the garage's config) the global stage drives
// up it (Graph Gain, seed 1: sensor above 2 m, the ramp's upper half, at 147 s); without them
// the robot never leaves the ground floor's level. (Not asserted: the run has collisions, the
// ground truth refusing a step over the ramp's side, which the robot's map, its surface seen
// in rings, assumes level; issue 23 keeps that open.)
TEST(Explorer, FloorEdgesTakeTheRobotUpARampItSawOnlyInRings) {
  Loaded l = load(gain::GainMethod::kGraph, std::string(GG_CONFIGS_DIR) + "/explore/garage.yaml");
  ExploreConfig& c = l.config;
  ASSERT_TRUE(c.loop.floor_frontiers);
  c.loop.max_sim_time_s = 200.0;
  const auto highest = [](const ExploreResult& r) {
    double z = -1e9;
    for (const TrajectorySample& s : r.trajectory) z = std::max(z, s.sensor.z());
    return z;
  };
  const ExploreResult on = Explorer(l.truth, c).run();
  EXPECT_GT(highest(on), 2.0);
  c.loop.floor_frontiers = false;
  const ExploreResult off = Explorer(l.truth, c).run();
  EXPECT_LT(highest(off), 1.0);
  EXPECT_EQ(off.termination, Termination::kNoCandidates);
}

TEST(Explorer, SameConfigAndSeedGiveTheSameRun) {
  const Loaded l = load(gain::GainMethod::kGraph);
  ExploreResult r[2];
  for (ExploreResult& x : r) {
    Explorer explorer(l.truth, l.config);
    x = explorer.run();
  }
  ASSERT_EQ(r[0].iterations.size(), r[1].iterations.size());
  for (std::size_t i = 0; i < r[0].iterations.size(); ++i) {
    const IterationRecord& a = r[0].iterations[i];
    const IterationRecord& b = r[1].iterations[i];
    EXPECT_EQ(a.nodes, b.nodes);
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.best_node, b.best_node);
    EXPECT_EQ(a.best_score, b.best_score);
    EXPECT_EQ(a.outcome, b.outcome);
  }
  ASSERT_EQ(r[0].trajectory.size(), r[1].trajectory.size());
  for (std::size_t i = 0; i < r[0].trajectory.size(); ++i) {
    ASSERT_EQ(r[0].trajectory[i].sensor, r[1].trajectory[i].sensor);
  }
  EXPECT_EQ(r[0].distance_m, r[1].distance_m);
  EXPECT_EQ(r[0].coverage.observed_m2, r[1].coverage.observed_m2);
}

TEST(Explorer, StopsCleanlyWhenAsked) {
  const Loaded l = load(gain::GainMethod::kGraph);
  Explorer explorer(l.truth, l.config);
  std::atomic<bool> stop{false};
  ExploreHooks hooks;
  hooks.stop = &stop;
  int calls = 0;
  hooks.progress = [&](const Progress&) {
    if (++calls == 2) stop = true;
  };
  const ExploreResult r = explorer.run(hooks);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.termination, Termination::kInterrupted);
  EXPECT_LE(r.iterations.size(), 3u);
  EXPECT_FALSE(r.coverage_samples.empty());
}

TEST(Explorer, RejectsAStartOutsideTheWorldAndBadLoopSettings) {
  Loaded l = load(gain::GainMethod::kGraph);
  world::GroundTruth outside("far", l.truth.grid(), Pose2{40.0, 2.0, 0.0}, std::nullopt);
  EXPECT_THROW(Explorer(outside, l.config), ConfigError);
  l.config.loop.max_speed_mps = -1.0;
  try {
    Explorer e(l.truth, l.config);
    FAIL() << "a negative speed was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed_mps"), std::string::npos) << e.what();
  }
  l.config.loop.max_speed_mps = 2.0;
  l.config.loop.reach_attempts = 0;
  l.config.loop.reach_radius_m = -1.0;
  try {
    Explorer e(l.truth, l.config);
    FAIL() << "no reach attempts and a negative reach radius were accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("reach_attempts"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reach_radius_m"), std::string::npos) << e.what();
  }
}

TEST(Explorer, NoFrontierLeftAndNoGainForAWatchdogPeriodEndsTheRun) {
  // The railing alcove, seed 2, where paper-literal Graph Gain keeps candidates once the map has no
  // frontier left, with the watchdog firing after every 2 s of local driving, as no coverage gain
  // counts as progress (as in the watchdog test below). With the rule on, the first global
  // iteration that finds no global frontier ends the run as explored out; with it off, such
  // iterations relocate the robot to the global graph's remaining candidates and the run goes on.
  const config::ExploreFile file =
      config::loadExploreFile(std::string(GG_CONFIGS_DIR) + "/explore/railing_alcove.yaml");
  const world::GroundTruth truth = config::loadWorld(file.world, file.overrides);
  ExploreConfig c = file.config;
  ASSERT_EQ(c.gain.method, gain::GainMethod::kGraph);
  ASSERT_TRUE(c.loop.end_without_frontiers);  // the default
  // The paper-literal Graph Gain, which counts explored space outside its hull and so keeps the
  // candidates this rule is for (graphgain's default weights known cells down:
  // docs/decisions/0010-graphgain-graph-gain.md).
  c.gain.known_cell_weight = 1.0;
  c.gain.beyond_window_passable = false;
  c.gain.hull_wall_radius_m = 0.0;
  c.seed = 2;
  c.loop.progress_timeout_s = 2.0;
  c.loop.stall_min_gain = 0.5;
  c.loop.max_sim_time_s = 600.0;
  // Without the reach plan, which here drives to the last frontiers (three plans, all found),
  // so that both runs end alike, with no candidate left: the rule is what this test is about.
  c.loop.reach_plan = false;
  const ExploreResult on = Explorer(truth, c).run();
  EXPECT_EQ(on.termination, Termination::kNoCandidates);
  ASSERT_FALSE(on.iterations.empty());
  const IterationRecord& last = on.iterations.back();
  EXPECT_EQ(last.stage, Stage::kGlobal);
  EXPECT_EQ(last.outcome, Outcome::kNoCandidate);
  EXPECT_EQ(last.frontiers, 0u);
  EXPECT_GE(on.coverage.observedFraction(), 0.99);
  EXPECT_TRUE(on.collisions.empty());

  c.loop.end_without_frontiers = false;
  const ExploreResult off = Explorer(truth, c).run();
  int relocations_without_frontiers = 0;
  for (const IterationRecord& it : off.iterations) {
    relocations_without_frontiers +=
        it.stage == Stage::kGlobal && it.frontiers == 0 && it.outcome == Outcome::kGlobalPlan;
  }
  EXPECT_GT(relocations_without_frontiers, 0);
  EXPECT_GT(off.sim_time_s, on.sim_time_s);
  EXPECT_TRUE(off.collisions.empty());
}

}  // namespace
}  // namespace gg::explore

namespace gg::explore {
namespace {

// Every shipped exploration config loads under the strict reader and validates.
TEST(ExploreConfigs, EveryShippedConfigLoads) {
  const std::string dir = std::string(GG_CONFIGS_DIR) + "/explore/";
  for (const char* name : {"railing_room", "railing_alcove", "railing_hall", "indoor_corridors",
                           "office", "narrow_passage", "outdoor", "geb079"}) {
    SCOPED_TRACE(name);
    const config::ExploreFile f = config::loadExploreFile(dir + name + ".yaml");
    EXPECT_FALSE(f.world.empty());
    EXPECT_EQ(f.config.robot.unobserved_floor, map::RobotConfig::UnobservedFloor::kAssumeLevel);
    EXPECT_EQ(f.config.planner_params.at("window_half_x"), "15");
    // The density bonus is off in exploration (see the configs' comment).
    EXPECT_EQ(f.config.gain.ranking.density_coeff, 0.0);
    // Exploration maps keep occupied voxels (thin rails), the library's MapConfig does not.
    EXPECT_TRUE(f.config.map.keep_occupied);
    EXPECT_FALSE(map::MapConfig().keep_occupied);
  }
}

}  // namespace
}  // namespace gg::explore

namespace gg::explore {
namespace {

TEST(Explorer, ReturnsHomeWhenAsked) {
  Loaded l = load(gain::GainMethod::kGraph);
  l.config.loop.return_home = true;
  Explorer explorer(l.truth, l.config);
  const ExploreResult r = explorer.run();
  EXPECT_EQ(r.termination, Termination::kReturnedHome);
  EXPECT_TRUE(r.returned_home);
  EXPECT_TRUE(r.completed);
  ASSERT_FALSE(r.trajectory.empty());
  const Vec3& end = r.trajectory.back().sensor;
  EXPECT_LT((end.head<2>() - Vec2(l.truth.start().x, l.truth.start().y)).norm(), 1.0);
  EXPECT_EQ(r.trajectory.back().stage, Stage::kHome);  // the way home is its own stage
  EXPECT_TRUE(r.collisions.empty());
}

TEST(Explorer, TheWatchdogRelocatesTheRobotWhenCoverageStopsGrowing) {
  // No coverage gain counts as progress (each is below stall_min_gain), so the 2 s watchdog
  // fires whenever the local stage has driven for 2 s: a global iteration that sends the robot
  // to a frontier or candidate, beyond the window where there is one, and the exploration still
  // completes. (It measures from the end of the start-up: from t = 0 it fired before the first
  // local iteration, and the global stage, without a graph yet, ended the run at 55 %.)
  Loaded l = load(gain::GainMethod::kGraph);
  l.config.loop.progress_timeout_s = 2.0;
  l.config.loop.stall_min_gain = 0.5;
  const ExploreResult r = Explorer(l.truth, l.config).run();
  EXPECT_GT(r.watchdog_relocations, 0);
  int global = 0;
  for (const IterationRecord& it : r.iterations) global += it.stage == Stage::kGlobal ? 1 : 0;
  EXPECT_GE(global, r.watchdog_relocations);
  EXPECT_TRUE(r.completed);
  EXPECT_GE(r.coverage.observedFraction(), 0.99);
  EXPECT_TRUE(r.collisions.empty());
  // Off, it never fires.
  l.config.loop.progress_timeout_s = 0.0;
  EXPECT_EQ(Explorer(l.truth, l.config).run().watchdog_relocations, 0);
}

TEST(Explorer, DrivingFarWithoutGainRelocatesOnceThenEndsTheRun) {
  // No gain counts (each is below the 50 % asked for), so after 3 m driven the robot is sent
  // to the global stage, and after 3 m more the run ends, naming the rule.
  Loaded l = load(gain::GainMethod::kUnknown);
  l.config.loop.gainless_distance_m = 3.0;
  l.config.loop.gainless_min_gain = 0.5;
  l.config.loop.progress_timeout_s = 0.0;
  const ExploreResult r = Explorer(l.truth, l.config).run();
  EXPECT_EQ(r.termination, Termination::kDrivenWithoutGain);
  EXPECT_STREQ(toString(r.termination), "driven_without_gain");
  EXPECT_EQ(r.gainless_relocations, 1);
  // The rule is checked between iterations, so the relocation's drive ends before it can.
  EXPECT_GE(r.distance_m, 6.0) << r.distance_m;
  EXPECT_LT(r.distance_m, 30.0) << r.distance_m;
  EXPECT_TRUE(r.collisions.empty());
  // With the shipped rule the same world explores out without it firing.
  l.config.loop.gainless_distance_m = LoopConfig().gainless_distance_m;
  l.config.loop.gainless_min_gain = LoopConfig().gainless_min_gain;
  const ExploreResult shipped = Explorer(l.truth, l.config).run();
  EXPECT_EQ(shipped.gainless_relocations, 0);
  EXPECT_NE(shipped.termination, Termination::kDrivenWithoutGain);
  // Off, it never fires.
  l.config.loop.gainless_distance_m = 0.0;
  l.config.loop.gainless_min_gain = 0.5;
  EXPECT_EQ(Explorer(l.truth, l.config).run().gainless_relocations, 0);
}

}  // namespace
}  // namespace gg::explore
