#ifndef GG_SRC_EXPLORE_EXPLORER_IMPL_H_
#define GG_SRC_EXPLORE_EXPLORER_IMPL_H_

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "gg/explore/explorer.h"
#include "gg/explore/frontiers.h"
#include "gg/explore/graph_reach_meter.h"
#include "gg/explore/relocation_attempts.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/local_stage.h"
#include "gg/planners/reach_planner.h"
#include "gg/sensor/simulated_lidar.h"

namespace gg::explore {

// The loop's state; explorer.cpp holds sensing and driving, explorer_run.cpp the stages,
// explorer_frontiers.cpp what the global stage tries at a frontier before giving it up.
struct Explorer::Impl {
  Impl(const world::GroundTruth& truth, const ExploreConfig& config);

  using Drive = DriveEnd;

  void updateSensor();
  // Footprint knowledge at every call; LiDAR scans due by simulated time (or one now when
  // forced); a coverage sample when due.
  // Returns whether a scan was taken.
  bool sense(bool force);
  // Whether the path ahead (LoopConfig::lookahead_m) crosses an obstacle in the robot's map.
  bool obstacleAhead();
  /// A refused step: what the bumper and wheels report at the refused position (see drive()).
  void feelContact(const Vec2& at);
  // Whether a refusal is a hole of a scanned floor: the ground truth's "unobserved floor", or a
  // drop under a footprint that meets a hole the scan floor model left (GroundTruth::scanHoleNear).
  bool isScanHoleRefusal(const CollisionEvent& e) const;
  void sampleCoverage();
  void record(Stage stage);
  std::optional<Termination> shouldStop(int iterations) const;
  // Whether LoopConfig::gainless_distance_m has been driven since the last gain of
  // gainless_min_gain (or since the relocation it caused).
  bool drivenWithoutGain() const {
    return config.loop.gainless_distance_m > 0.0 &&
           result.distance_m - gainless_mark_m >= config.loop.gainless_distance_m;
  }
  void startup();
  // Drives the driver's path for at most max_time_s of simulated time.
  Drive drive(Stage stage, double max_time_s);
  // Reverses along the recorded trajectory by LoopConfig::backoff_m after a refused step.
  void backOff(Stage stage);
  gain::ExplorationRanker& shadowRanker();

  // explorer_run.cpp
  void localIteration(IterationRecord& rec);
  // escape: started by the watchdog, so the target lies beyond the sliding window if possible.
  std::optional<Termination> globalIteration(IterationRecord& rec, bool escape);
  // A relocation toward the nearest reachable global frontier cluster (beyond min_distance, if
  // > 0; chooseFrontierTarget()), or nullopt.
  std::optional<std::pair<Candidate, std::vector<int>>> frontierRelocation(int from,
                                                                           double min_distance);
  void snapshot(const IterationRecord& rec);
  // Joins the merged local graph's root to nearby global nodes of other graphs
  // (LoopConfig::link_radius_m); `ids` are the local graph's global indices.
  void linkRoot(const std::vector<int>& ids);
  // Removes the edges of a global path that the robot's map now shows blocked.
  void dropBlockedEdges(const std::vector<int>& path);
  // What a global drive's ending teaches (RelocationAttempts): blocked edges go, targets that
  // cannot be reached or have been looked at are given up.
  // A reach plan there (LoopConfig::reach_plan) records its outcome in `rec`.
  void afterRelocation(Drive d, const Candidate& target, const std::vector<int>& path,
                       IterationRecord& rec);
  // The frontier approach (LoopConfig::frontier_approach): a frontier within the clean radius
  // that the robot does not see but a node of the last local graph does is driven to, once,
  // along the graph, before the global stage gives the frontiers here up; false when none.
  bool approachFrontier(IterationRecord& rec);
  // The reach plan (LoopConfig::reach_plan): a way to within reach_radius_m of the frontier
  // at `f` (sensor height) planned on the robot's map (planners::ReachPlanner), merged into the
  // global graph and driven; not for a frontier within reach_radius_m of one planned for before.
  // Returns whether the robot drove it.
  bool reachFrontier(const Vec3& f, IterationRecord* rec);
  // reachFrontier() for the frontier clusters within the clean radius of the robot, nearest
  // first (their representative: the member nearest to the robot), before the global stage's
  // clean gives them up; false when no way to any was found.
  bool reachFrontiersHere(IterationRecord& rec);
  // Gives up the frontier cluster at `at` (its level: Frontiers::clean) for good and records it
  // with `reason` (unless it removed no frontier and `record_if_none` is false: the global stage's
  // clean at the robot).
  void giveUpFrontier(const Vec3& at, const char* reason, bool record_if_none = true);
  // The least height between two floors the robot could stand on (its body's top above the
  // ground, as world::FloorAnalysis::layer_gap): nodes within it of the robot stand on its storey.
  double layerGap() const { return config.robot.ground_clearance + config.robot.body_height; }
  // The global node the way home starts from.
  int homeStart();
  // Drives back to the start along the global graph (LoopConfig::return_home).
  std::optional<Termination> returnHome();
  void finish(Termination why);

  const world::GroundTruth& truth;
  ExploreConfig config;
  world::FloorAnalysis floor;
  std::unique_ptr<map::OccupancyMap> map;
  map::RobotConfig planning_robot;  // planningRobot(): the body the classifier checks
  std::shared_ptr<map::StateClassifier> classifier;
  std::unique_ptr<sensor::SimulatedLidar> lidar;
  sensor::Scan scan;
  std::unique_ptr<CoverageMeter> coverage;
  std::unique_ptr<GraphReachMeter> reach;  // graph reach of `graph`, kept up to date
  std::unique_ptr<RobotDriver> driver;
  std::unique_ptr<planners::LocalStage> local;
  Aabb local_bounds;  // the local stage's state space
  std::unique_ptr<gain::ExplorationRanker> shadow;
  GlobalGraph graph;
  Frontiers frontiers;
  const Hooks* hooks = nullptr;

  RobotPose pose;
  Vec3 sensor = Vec3::Zero();
  double t = 0.0;
  double next_scan_t = 0.0;
  double next_coverage_t = 0.0;
  double last_gain_t = 0.0;
  double best_observed = -1.0;
  // The distance rule (LoopConfig::gainless_distance_m): observed coverage and distance at the
  // last gain, and whether the robot has been relocated since.
  double gainless_mark_observed = -1.0;
  double gainless_mark_m = 0.0;
  bool gainless_relocated = false;
  double scan_ms = 0.0;  // since the last iteration
  int no_gain_windows = 0;
  int root_node = -1;  // the global node of the last local graph's root
  // The frontier the last frontier relocation drives to, if it was one.
  std::optional<Vec3> relocation_frontier;
  // Frontiers the global stage has approached (LoopConfig::frontier_approach): once each.
  std::vector<Vec3> approached_frontiers;
  // The reach plan's planner and the frontiers it has planned for, once each (per level: a
  // frontier on the deck above one planned for is another).
  std::unique_ptr<planners::ReachPlanner> reach_planner;
  std::vector<Vec3> reach_tried;
  // The path index of the waypoint the robot was driving to when a step was last refused.
  std::size_t blocked_index = 0;
  // Relocation attempts that ended short of or at each target.
  RelocationAttempts attempts;
  std::vector<double> gain_scratch[2];
  std::vector<std::uint8_t> in_local_graph;  // linkRoot's scratch, one flag per global node
  /// Ground-truth obstacle voxels the robot has touched: written into its map again after every
  /// scan, since the misses of later scans would otherwise clear a thin rail's voxel again.
  std::vector<Vec3> contacts;
  /// Where steps were refused (x, y), to recognise a step refused again at the same place.
  std::vector<Vec2> refusals;
  ExploreResult result;
};

}  // namespace gg::explore

#endif  // GG_SRC_EXPLORE_EXPLORER_IMPL_H_
