#ifndef GG_EXPLORE_EXPLORE_CONFIG_H_
#define GG_EXPLORE_EXPLORE_CONFIG_H_

#include <map>
#include <string>

#include "gg/gain/gain_config.h"
#include "gg/hull/hull_config.h"
#include "gg/map/map_config.h"
#include "gg/map/robot_config.h"
#include "gg/sensor/lidar_config.h"

namespace gg::explore {

/// Settings of the exploration loop (the `loop` section of configs/explore/*.yaml).
struct LoopConfig {
  /// Top speed (CMU's ground vehicle: 2 m/s) and turn-rate limit (deg/s).
  double max_speed_mps = 2.0;
  double max_yaw_rate_dps = 90.0;
  /// Simulated time step of the robot's motion; every step is checked against the ground truth.
  double control_dt_s = 0.05;
  /// The robot turns in place while the heading error exceeds this, else drives and steers. 0
  /// (the default): it turns onto each edge exactly and then drives it straight, since the
  /// planner validates straight edges (docs/decisions/0007-straight-edges-no-margin.md).
  double turn_in_place_deg = 0.0;
  /// The path's first waypoint counts as reached within this distance (m); the path starts at the
  /// robot. Later waypoints are driven onto exactly.
  double waypoint_tolerance_m = 0.1;
  /// At every scan the robot checks this much of its path ahead against its map (the classifier's
  /// motion check) and stops before an obstacle it has just seen (CMU's stack: the local
  /// planner on the terrain map), so it replans instead of driving into it.
  double lookahead_m = 2.0;
  /// The planner and the lookahead check the robot's body grown by this much (radius, or
  /// half length and half width) on top of the sweep cover of planningRobot(); the ground
  /// truth checks the true body. Off by default (docs/decisions/0007-straight-edges-no-margin.md).
  double planning_margin_m = 0.0;
  /// After a refused step the robot reverses this far along the way it came (a bumper's
  /// recovery), so that the next plan starts clear of what it touched. Without it the robot's
  /// own pose was invalid in its map after the contact, the local stage could not plan, and
  /// every global path began with the same refused step (default world, seed 2, at the pit's
  /// edge: hundreds of refusals in a row). 0 disables it.
  double backoff_m = 0.6;
  /// The local stage replans after this much simulated time of driving (or on reaching the
  /// viewpoint): at 2 m/s the robot drives at most 4 m of a plan before the next.
  double replan_period_s = 2.0;
  /// Consecutive local iterations without a viewpoint before the global stage relocates the
  /// robot (DSVP's indoor keepTryingNum is 3 extra growths; the issue: 2-3 windows).
  int no_gain_windows = 2;
  /// DSVP's mission watchdog: when the local stage keeps choosing viewpoints but observed
  /// coverage has not grown for this long (simulated s), the goal is abandoned and the global
  /// stage relocates the robot (0 disables it). It breaks the loops between viewpoints whose gain
  /// never materialises, e.g. space that only a detour reveals.
  double progress_timeout_s = 30.0;
  /// A global iteration that finds no global frontier left, progress_timeout_s or more after the
  /// last observed-coverage gain (always so at a watchdog escape), ends the run as explored out
  /// (`no_candidates`, or the drive home) instead of relocating to the global graph's remaining
  /// candidates: with no frontier in the map, their gain is one the map cannot confirm
  /// (docs/decisions/0005-end-without-frontiers.md).
  bool end_without_frontiers = true;
  /// When a frontier relocation reached its node and the local stage then finds no viewpoint,
  /// drive once to the local graph's node nearest along the graph that sees the frontier: the
  /// global graph's node may not (the second pass of the frontier targets takes any node), and
  /// a room behind a corner door seen from the corridor offered Unknown Gain no viewpoint, so
  /// the run ended with the room unexplored (office world, seed 3: 97.8 %). false: no approach.
  bool frontier_approach = true;
  /// The reach plan (docs/decisions/0016-reach-plan.md): before the global stage gives up a
  /// frontier the graph did not get to (the clean at the robot, "not_seen_from_the_graph"), a
  /// goal-directed plan on the robot's map (planners::ReachPlanner: the planner in goal mode,
  /// without the exploration graph's 0.8 m node spacing) looks for a way to within
  /// reach_radius_m of it, in at most reach_attempts extension attempts (none for a frontier
  /// within reach_radius_m of one planned for before);
  /// the robot drives a way found. A 0.9 m door that no exploration node happened to line up
  /// with kept the robot in its start office (office world, seed 4: 3.4 %). false: no plan.
  bool reach_plan = true;
  /// Floor edges (floor_edges.h, decision 0018): each global iteration also looks for the
  /// frontiers of the other levels in the window (observed floor ending in unobserved floor
  /// with room for the body, off the robot's own floor), so a ramp whose surface the robot saw
  /// only in rings is a target. Off by default: on single-storey worlds the edges of steps,
  /// platforms and slopes made runs slower (railing room, Graph Gain, seed 1: 30.0 -> 67.1 s;
  /// outdoor, 600 s: 96.8 -> 73.8 %); the multi-storey explore configs turn it on (without it
  /// the robot never climbs a ramp it has not seen whole: garage, issue 23).
  bool floor_frontiers = false;
  /// With floor_frontiers: look for the floor edges in the box of the map's known voxels, not
  /// only in the window around the robot. A robot whose global iterations all happen more than
  /// a window away from a ramp it saw never registers the ramp's edges (the garage's second
  /// ramp, along the wall of the deck it rises from). Off by default: on the garage (seeds 1-5,
  /// both gains) 5 of 10 runs explored every storey against 6 of 10 with the window, and it costs
  /// more (the global stage's 95th-percentile time per iteration 142-472 ms against 65-78 ms with
  /// the window; docs/results/2026-12-25-floor-returns.md).
  bool floor_frontiers_whole_map = false;
  int reach_attempts = 4000;
  double reach_radius_m = 1.0;
  /// On entering the global stage, candidates this close (x/y) to the robot are dropped: the
  /// local stage has just looked there and found nothing (DSVP "cleans" frontiers within 3 m).
  double clean_radius_m = 3.0;
  /// Spacing of the global frontiers' lattice (DSVP: 0.8 m) and how far (x/y) a frontier may lie
  /// from the global-graph node the robot drives to for it (DSVP: sensor range + gain range).
  double frontier_lattice_m = 0.8;
  double frontier_reach_m = 20.0;
  /// Candidates within this x/y distance of a new local graph's node are rescored by it.
  double candidate_refresh_m = 1.0;
  /// Local graph nodes closer than this (3-D) to a global node are merged into it.
  double merge_distance_m = 0.05;
  /// After each merge the local graph's root (the robot) is joined to up to three global nodes
  /// of other graphs within this x/y distance whose straight motion from it is free in the map
  /// (DSVP joins its local graph to the global one the same way). A local graph joins the
  /// global graph only where its nodes coincide with global ones (its seeds); a window without
  /// seeds, after a drive that ends short of its last waypoint, is an island, and from an
  /// island every frontier looks unreachable. 0 disables it.
  double link_radius_m = 2.0;
  /// Simulated time between two coverage samples (coverage.csv, stall detection).
  double coverage_period_s = 1.0;
  /// A full turn in place at start-up, scanning (DSVP's robots start with a short move).
  bool startup_turn = true;
  /// Caps: local + global iterations and simulated time; stall: no observed-coverage gain
  /// (> stall_min_gain, as a fraction) for this long.
  int max_iterations = 3000;
  double max_sim_time_s = 3600.0;
  double stall_time_s = 300.0;
  double stall_min_gain = 1e-4;
  /// The stall rule in distance: when the robot has driven this far (m) while observed coverage
  /// grew by no more than gainless_min_gain (a fraction), the local stage's goal is abandoned and
  /// the global stage relocates the robot (`gainless_relocations`); when it then drives as far
  /// again without that gain, the run ends (`driven_without_gain`). A robot shuttling in a
  /// passage gains a little now and then, which the time rule's 1e-4 never stops (a scanned
  /// courtyard: 1,132 m back and forth, 25 % observed after 900 s). 0 disables it.
  double gainless_distance_m = 200.0;
  double gainless_min_gain = 0.002;
  /// Drive back to the start when explored out (DSVP's "return home"): no candidate left (the
  /// run then ends kReturnedHome), or stalled or driven without gain (which stay the ending).
  bool return_home = false;
  /// Wall-clock safety limit of one local planning iteration.
  double planner_time_limit_s = 30.0;
  /// An exploration-wide V_ch memory for the local stage (planners::VchMemory): the successful
  /// and occupied points of every window, added near the next window. False: the paper's V_ch.
  bool global_vch_memory = false;

  /// Throws gg::ConfigError naming every invalid field.
  void validate() const;
};

/// RobotConfig's defaults with RobotConfig::UnobservedFloor::kAssumeLevel.
inline map::RobotConfig assumeLevelRobot() {
  map::RobotConfig r;
  r.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;
  return r;
}

/// MapConfig's defaults with MapConfig::keep_occupied, 0.1 m terrain evidence
/// (MapConfig::terrain_resolution), which finds the drops at a pit's rim that the voxels hide,
/// and the exact footprint (MapConfig::exact_footprint), which passes 0.9 m doors at 0.3 m voxels
/// (docs/decisions/0011-exact-footprint.md).
inline map::MapConfig explorationMap() {
  map::MapConfig m;
  m.keep_occupied = true;
  m.terrain_resolution = 0.1;
  m.exact_footprint = true;
  return m;
}

/// GainConfig's defaults with DSVP's node-density bonus off (RankingConfig::density_coeff = 0;
/// docs/decisions/0001-density-term-off.md) and graphgain's Graph Gain: known cells worth 0.25,
/// the window's edge passable, the map's walls within 1 m of V_ch in the hull
/// (docs/decisions/0010-graphgain-graph-gain.md). The library defaults stay DSVP's and the
/// paper's (0.1; 1, false, 0).
inline gain::GainConfig explorationGain() {
  gain::GainConfig g;
  g.ranking.density_coeff = 0.0;
  g.known_cell_weight = 0.25;
  g.beyond_window_passable = true;
  g.hull_wall_radius_m = 1.0;
  return g;
}

/// Everything an exploration run needs besides the world: one configs/explore/*.yaml.
struct ExploreConfig {
  /// The robot; unobserved floor is assumed level, as DSVP's terrain map does
  /// (docs/decisions/0006-assume-level-floor.md).
  map::RobotConfig robot = assumeLevelRobot();
  sensor::LidarConfig sensor;
  /// The map keeps occupied voxels against later misses (docs/decisions/0002-keep-occupied.md).
  map::MapConfig map = explorationMap();
  /// ExplorationRRG's parameters (declareParam names); the window follows the gain's.
  std::map<std::string, std::string> planner_params;
  /// The gain without the node-density bonus (docs/decisions/0001-density-term-off.md).
  gain::GainConfig gain = explorationGain();
  hull::HullConfig hull;
  LoopConfig loop;
  /// Evaluate the other gain on the same trees at every iteration (timed, not deciding).
  bool shadow_gain = false;
  unsigned seed = 1;

  /// Validates every part. @throws gg::ConfigError.
  void validate() const;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_EXPLORE_CONFIG_H_
