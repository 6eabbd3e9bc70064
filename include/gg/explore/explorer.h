#ifndef GG_EXPLORE_EXPLORER_H_
#define GG_EXPLORE_EXPLORER_H_

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/explore/coverage_meter.h"
#include "gg/explore/explore_config.h"
#include "gg/explore/global_graph.h"
#include "gg/explore/robot_driver.h"
#include "gg/gain/exploration_ranker.h"
#include "gg/hull/labeled_polygon.h"
#include "gg/map/occupancy_map.h"
#include "gg/planners/local_stage.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"
#include "gg/world/refusal.h"

namespace gg::explore {

/// Which part of the loop the robot is in.
/// What the robot is doing: the start-up turn, the local or the global stage, or the way home
/// (LoopConfig::return_home), which drives along the global graph as a relocation does.
enum class Stage { kStartup, kLocal, kGlobal, kHome };
const char* toString(Stage s);

/// Why an exploration ended.
enum class Termination {
  kNoCandidates,  ///< The global stage found no candidate left: explored out.
  kReturnedHome,  ///< As kNoCandidates, then the robot drove back to its start.
  kIterationCap,  ///< LoopConfig::max_iterations.
  kSimTimeCap,    ///< LoopConfig::max_sim_time_s.
  kStalled,       ///< No observed-coverage gain for LoopConfig::stall_time_s.
  /// LoopConfig::gainless_distance_m driven twice without gain, a relocation between.
  kDrivenWithoutGain,
  kInterrupted,  ///< The caller's stop flag (SIGINT / SIGTERM in the tool).
};
const char* toString(Termination t);

/// What one local or global iteration decided.
enum class Outcome {
  kLocalPlan,
  kNoGain,
  kInvalidStart,
  kGlobalPlan,    ///< Relocation to a gain candidate.
  kFrontierPlan,  ///< Relocation toward a global frontier (no gain candidate was left).
  kNoCandidate,
  /// No viewpoint after a frontier relocation reached its node: the drive to the local graph's
  /// node nearest along it that sees the frontier (LoopConfig::frontier_approach).
  kFrontierApproach,
  /// A way to a frontier the graph did not get to, planned on the robot's map and driven
  /// (LoopConfig::reach_plan).
  kReachPlan
};
const char* toString(Outcome o);

/// The body the exploration's planner and look-ahead check: `robot` grown so that the body at
/// samples `motion_step` apart covers the body swept between them (cylinder radius
/// sqrt(r^2 + (step/2)^2), box extents + step), plus `margin` (loop.planning_margin_m). The
/// ground truth checks `robot` itself.
map::RobotConfig planningRobot(const map::RobotConfig& robot, double motion_step, double margin);

/// One coverage sample (LoopConfig: every coverage period of simulated time).
struct CoverageSample {
  double t_s = 0.0;
  double observed = 0.0;  ///< Observed coverage fraction.
  double floor = 0.0;     ///< Floor-surface coverage fraction.
  double explored_volume_m3 = 0.0;
  double distance_m = 0.0;
  /// Graph reach (Explorer::graphReach()) of the global graph at this time.
  double graph_reach = 0.0;
  /// Per storey (world::FloorAnalysis::storeys), only for a world of several storeys (empty
  /// otherwise): observed coverage and graph reach of each storey's reachable floor.
  std::vector<double> storey_observed, storey_graph_reach;
};

/// One control step of the robot.
struct TrajectorySample {
  double t_s = 0.0;
  Vec3 sensor = Vec3::Zero();  ///< Sensor position (world frame).
  double yaw = 0.0;
  Stage stage = Stage::kStartup;
};

/// Wall-clock time of the phases of one iteration (ms); not deterministic.
struct PhaseTimes {
  double scan_ms = 0.0;         ///< Ray casting and map insertion since the previous iteration.
  double tree_ms = 0.0;         ///< Graph growth: solve() minus its rankings.
  double hull_ms = 0.0;         ///< Every hull the planner's rankings built.
  double gain_ms = 0.0;         ///< Every volumetric gain and score of those rankings.
  double final_gain_ms = 0.0;   ///< Hull + volumetric gain of the final ranking alone.
  double shadow_gain_ms = 0.0;  ///< Hull + gain of the other method on the final tree.
  double selection_ms = 0.0;    ///< Global-graph merge, candidates, path adoption.
  double global_ms = 0.0;       ///< Global stage: relocation search (A*).
};

/// One iteration of the loop (deterministic for a given config and seed).
struct IterationRecord {
  int iteration = 0;
  double t_s = 0.0;
  Stage stage = Stage::kLocal;
  std::size_t nodes = 0, edges = 0;
  std::size_t failures[4] = {0, 0, 0, 0};  ///< By PointLabel (index 0 unused).
  std::size_t carried_vch = 0;             ///< Failure records carried from earlier windows.
  std::size_t frontiers = 0;               ///< Global frontiers known after the iteration.
  int best_node = -1;
  double best_gain_m3 = 0.0;
  double best_score = 0.0;
  Outcome outcome = Outcome::kNoGain;
  bool hit_time_limit = false;
  PhaseTimes wall;
};

/// A collision: a control step the ground truth did not allow.
struct CollisionEvent {
  double t_s = 0.0;
  Vec2 from = Vec2::Zero();  ///< Where the robot stood.
  Vec2 to = Vec2::Zero();    ///< Where the refused step would have taken it.
  std::string reason;        ///< The ground truth's reason in words (world::BodyCheck).
  /// The ground truth's rule that refused the step.
  world::RefusalKind kind = world::RefusalKind::kNone;
};

/// A frontier cluster the global stage gave up for good (Frontiers::clean), and why.
struct GivenUpFrontier {
  double t_s = 0.0;
  Vec2 at = Vec2::Zero();  ///< The cluster's representative frontier (x, y).
  /// The known frontiers that giving it up removed (those within LoopConfig::clean_radius_m).
  std::size_t frontiers = 0;
  /// "no_graph_node_within_reach": no global-graph node within LoopConfig::frontier_reach_m;
  /// "not_seen_from_the_graph": reached twice and still a frontier; "stopped_short_twice": the
  /// map showed the way blocked twice; "refused_by_ground_truth": a step toward it was refused;
  /// "no_viewpoint_here": the frontiers around the robot when a global iteration began (the
  /// local stage found no viewpoint there; `at` is the robot's position).
  std::string reason;
};

/// The outcome of a run on one storey (world::FloorAnalysis::storeys, same order).
struct StoreyResult {
  double mean_ground_z = 0.0;      ///< The storey's mean ground height (m).
  double reachable_m2 = 0.0;       ///< Its reachable floor.
  double observed_coverage = 0.0;  ///< Coverage::storeys' observed fraction at the end.
  double graph_reach = 0.0;        ///< GraphReachMeter::storeyFraction at the end.
  bool visited = false;            ///< Whether the robot stood on it at a trajectory sample.
};

/// The outcome of a run.
struct ExploreResult {
  Termination termination = Termination::kInterrupted;
  /// False only when the run was interrupted (every other ending is a finished run).
  bool completed = false;
  /// The robot drove back to its start after exploring out (LoopConfig::return_home): after no
  /// candidate was left (termination kReturnedHome), or after kStalled or kDrivenWithoutGain,
  /// which stay the termination.
  bool returned_home = false;
  double sim_time_s = 0.0;
  double distance_m = 0.0;
  Coverage coverage;                  ///< At the end.
  double graph_reach = 0.0;           ///< See Explorer::graphReach().
  std::vector<StoreyResult> storeys;  ///< Per storey; one for a world without stacked floor.
  std::optional<double> time_to_95_s, time_to_99_s;
  /// First coverage samples at which graph reach reached 95 % and 99 %.
  std::optional<double> reach_time_to_95_s, reach_time_to_99_s;
  int local_iterations = 0, global_relocations = 0;
  /// Local iterations and reach plans that hit the wall-clock safety limit.
  int planner_time_limits = 0;
  /// Times the watchdog (LoopConfig::progress_timeout_s) sent the robot to the global stage.
  int watchdog_relocations = 0;
  /// Relocations after LoopConfig::gainless_distance_m driven without gain.
  int gainless_relocations = 0;
  /// Reach plans (LoopConfig::reach_plan) made, and those that found a way.
  int reach_plans = 0, reach_plans_found = 0;
  /// Times the robot stopped because its map showed an obstacle on the path ahead.
  int obstacle_stops = 0;
  std::vector<CollisionEvent> collisions;
  /// Ground-truth refusals at holes of a scanned floor, not collisions (the scan never saw the
  /// floor there): reason "unobserved floor", or a drop at a hole the floor model left.
  std::vector<CollisionEvent> scan_hole_refusals;
  /// Every frontier cluster given up, in order.
  std::vector<GivenUpFrontier> given_up_frontiers;
  /// Frontiers the robot's map still held at the end (known, not given up).
  std::size_t frontiers_left = 0;
  std::vector<CoverageSample> coverage_samples;
  std::vector<TrajectorySample> trajectory;
  std::vector<IterationRecord> iterations;
  double wall_s = 0.0;
};

/// What a snapshot picture needs, handed to Hooks::snapshot after an iteration's ranking.
struct SnapshotView {
  const IterationRecord& record;
  Vec3 sensor;
  double yaw;
  const ExplorationTree& tree;
  const gain::RankingResult& ranking;  ///< The deciding method's final ranking.
  const hull::LabeledPolygon& hull;    ///< Map frame: add frame_origin.
  Vec3 frame_origin;
  const std::vector<double>& graph_gain;    ///< Per node, m^3 (computed for the snapshot).
  const std::vector<double>& unknown_gain;  ///< Per node, m^3.
  Aabb window;
  const map::OccupancyMap& map;
  /// The hull's storey band (HullConfig::storey_band_m): which of the tree's points it holds.
  double storey_band_m = 0.0;
};

/// A local planning problem as the planner saw it, handed to Hooks::problem right after the
/// iteration's solve() (the map is still the one it planned on): what `graphgain explore
/// --save-snapshots` writes for `graphgain bench planner`.
struct ProblemView {
  const IterationRecord& record;
  const planners::LocalPlanInputs& inputs;
  double yaw;
  Aabb bounds;  ///< The state space's bounds (world frame, sensor heights included).
  /// The deciding method's viewpoint (the end of the chosen path), if the iteration chose one.
  std::optional<Vec3> viewpoint;
  const map::OccupancyMap& map;
};

/// Live progress, once per iteration.
struct Progress {
  double t_s = 0.0;
  double observed = 0.0;
  int iteration = 0;
  Stage stage = Stage::kStartup;
};

/// What the caller of Explorer::run() observes and controls; every member is optional.
struct ExploreHooks {
  std::function<void(const Progress&)> progress;
  /// Whether iteration i wants a snapshot (both gains are then computed on its tree).
  std::function<bool(int)> wants_snapshot;
  std::function<void(const SnapshotView&)> snapshot;
  /// Whether local iteration i's planning problem is wanted, and its receiver.
  std::function<bool(int)> wants_problem;
  std::function<void(const ProblemView&)> problem;
  const std::atomic<bool>* stop = nullptr;  ///< Set to end the run as kInterrupted.
};

/// The exploration loop: a simulated ground robot explores a ground truth with the local stage
/// (ExplorationRRG in a sliding window, seeded with its previous graph and V_ch), the deciding
/// gain (GainConfig::method) and DSVP's global stage, sensing with a simulated LiDAR at its rate
/// in simulated time. docs/exploration.md ("The loop") gives the order of events.
class Explorer {
 public:
  using Hooks = ExploreHooks;

  /// Analyses the floor, builds the map, the sensor and the planner.
  /// @throws ConfigError / InputError on invalid settings or a start that is not standable.
  Explorer(const world::GroundTruth& truth, const ExploreConfig& config);
  ~Explorer();
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;

  /// Runs to termination. Call once.
  ExploreResult run(const Hooks& hooks = Hooks());

  const map::OccupancyMap& map() const;
  const world::FloorAnalysis& floor() const;
  const GlobalGraph& globalGraph() const;
  /// Fraction of the reachable floor within `radius` (x/y) of a global-graph node standing on
  /// the same ground (within the step limit): where the RRG expanded.
  double graphReach(double radius = 1.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_EXPLORER_H_
