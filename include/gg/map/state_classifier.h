#ifndef GG_MAP_STATE_CLASSIFIER_H_
#define GG_MAP_STATE_CLASSIFIER_H_

#include <cstdint>
#include <optional>
#include <string>

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_collision.h"
#include "gg/map/robot_config.h"

namespace gg::map {

/// Class of a robot state for the planner.
enum class StateClass : std::uint8_t {
  kFree,          ///< Traversable, collision free and observed.
  kOccupied,      ///< Body collides with a known obstacle, or the terrain is untraversable.
  kUnknown,       ///< Footprint floor or the slab around the sensor is not observed (frontier).
  kOutsideWindow  ///< Outside the planning window.
};

/// Human-readable name ("free", "occupied", "unknown", "outside_window").
const char* toString(StateClass c);

/// Which rule decided a state that is not free (kNone for a free state).
enum class StateReason : std::uint8_t {
  kNone,            ///< Free.
  kOutsideWindow,   ///< Outside the planning window.
  kNotAddressable,  ///< Not finite, or outside the map's addressable range.
  /// A footprint column is observed free below the step limit (a ditch), or the terrain evidence
  /// shows a ray below the floor within the drop clearance (MapConfig::drop_clearance).
  kDrop,
  kStep,  ///< The ground is higher or lower than the reference by more than a step.
  /// The footprint's ground heights (voxel tops, or the terrain evidence's exact returns) spread
  /// beyond the step or slope limit.
  kRoughTerrain,
  /// The body overlaps a known occupied voxel, or a terrain evidence cell with a return within
  /// the body's heights.
  kBodyCollision,
  kFloorUnobserved,  ///< Too few footprint columns have observed ground.
  kSlabUnobserved    ///< A voxel of the slab around the sensor over the footprint is unknown.
};

/// Snake-case name of a reason ("body_collision", ...).
const char* toString(StateReason r);

/// Axis-aligned planning window in x and y around a centre (DSVP's sliding window).
struct Window {
  Vec2 center = Vec2::Zero();
  Vec2 half_extent = Vec2(15.0, 15.0);
  bool contains(double x, double y) const;
};

/// Result of classifying one state.
struct StateResult {
  StateClass state = StateClass::kUnknown;
  double ground_z = 0.0;         ///< Ground height under the footprint (reference if unknown).
  Vec3 position = Vec3::Zero();  ///< Sensor position: (x, y, ground_z + sensor_height).
  StateReason reason = StateReason::kNone;  ///< The rule that decided a non-free state.
  /// kStep: signed height of the step (m); kRoughTerrain: height spread under the footprint (m).
  double step_m = 0.0;
  /// kRoughTerrain: the slope the rule compared with the limit (RobotConfig::slopeDeg, degrees).
  double slope_deg = 0.0;
  /// kBodyCollision: the body centre that collides (world frame).
  Vec3 body_center = Vec3::Zero();
};

/// One sentence saying why a state is what it is, e.g. "occupied: body collision with a known
/// obstacle (body centre at (1.20, 3.00, 0.60))" or "occupied: untraversable step of 0.35 m".
std::string describe(const StateResult& result, const RobotConfig& robot);

/// Result of classifying a motion: the first failing sample and its class.
struct MotionResult {
  StateClass state = StateClass::kFree;  ///< kFree when the whole motion is valid.
  double fraction = 1.0;                 ///< Fraction along the motion of the failing sample.
  Vec3 failure_point = Vec3::Zero();     ///< Sensor position of the failing sample.
  double last_valid_fraction = 1.0;      ///< Fraction of the last valid sample.
  Vec3 last_valid = Vec3::Zero();        ///< Sensor position of the last valid sample.
};

/// Classifies robot states and motions against the robot's map (the planner's one query).
///
/// Rules, in order: outside the window; terrain (the ground of every map column under the
/// footprint is searched within +-(max_step + res/2) of the reference ground: a column observed
/// free all the way down is a drop, a height spread beyond the step or slope limit is a step,
/// both untraversable = occupied; too few columns with observed ground = unknown; with the map's
/// terrain evidence, a ray below the floor near the footprint or an exact height spread beyond
/// the limits = occupied, see MapConfig::terrain_resolution); FCL body
/// collision against known occupied cells, or the terrain evidence's returns within the body's
/// heights = occupied; any unknown cell in the slab of
/// +-observed_half_height around the sensor over the footprint = unknown; otherwise free. With
/// MapConfig::exact_footprint the voxel rules (ground, FCL body, slab) see the footprint's core
/// (voxelCore) and the terrain evidence checks its rim: returns in the body's heights, and an
/// occupied body voxel under the rim only where rays passed over the part the rim covers.
/// Occupied takes precedence over unknown. Half a voxel of height tolerance absorbs the map's
/// height quantisation. The ground is the quantised ground of ground_level.h (the top face of the
/// highest occupied voxel). Positions are world coordinates; the map frame is internal.
///
/// Thread safety: every method is const and may run concurrently, as long as the map is not
/// written meanwhile.
class StateClassifier {
 public:
  /// Keeps a reference to `map`, which must outlive the classifier.
  StateClassifier(const OccupancyMap& map, const RobotConfig& robot);

  /// Sets or clears (nullopt) the planning window.
  void setWindow(const std::optional<Window>& window) { window_ = window; }
  const std::optional<Window>& window() const { return window_; }
  const RobotConfig& robot() const { return robot_; }
  const OccupancyMap& map() const { return map_; }

  /// Spacing of the samples along a motion (m); default half the map resolution.
  double motionStep() const { return motion_step_; }
  /// @throws ConfigError when step is not positive.
  void setMotionStep(double step);

  /// Turns the exact accelerations on (default) or off: the voxel broad phase before FCL's body
  /// collision (FCL still decides every collision) and, in classifyMotion, a per-motion memo of
  /// voxel states (the map is fixed during the call). Results are identical either way (tested);
  /// benchmarks compare the two.
  void setFastPaths(bool on) { fast_paths_ = on; }

  /// While alive, the motion checks of this thread on this classifier share one memo of voxel
  /// states (cleared when full) instead of one per motion: for a planner's solve(), whose
  /// motions share their nodes' footprints. The map must not change while a scope is alive.
  /// Results are the same with or without it. Nested scopes are no-ops.
  class MemoScope {
   public:
    explicit MemoScope(const StateClassifier& classifier);
    ~MemoScope();
    MemoScope(const MemoScope&) = delete;
    MemoScope& operator=(const MemoScope&) = delete;

   private:
    bool active_ = false;
  };

  /// Classifies the robot standing at (x, y), with ground searched near `ref_ground_z`.
  StateResult classifyAt(double x, double y, double ref_ground_z, double yaw = 0.0) const;
  /// Classifies a state given by its sensor position (reference ground = z - sensor_height).
  StateResult classify(const Vec3& sensor_position, double yaw = 0.0) const;
  /// Classifies the straight motion between two sensor positions; the robot follows the terrain
  /// (each sample's ground is searched near the previous sample's ground).
  ///
  /// Results are remembered per thread (with the fast paths on, for motions inside the window):
  /// a motion asked again returns the remembered result while no voxel under its swept
  /// footprint has changed state since (OccupancyMap::lastChange). The exploration planner
  /// re-checks its previous graph's edges at every solve, and most lie where the map did not
  /// change; the result is the one a fresh check gives (tested).
  MotionResult classifyMotion(const Vec3& from, const Vec3& to, double yaw = 0.0) const;
  /// Classifies the motion between two states whose heights are their own (graph nodes, path
  /// waypoints) as classifyMotion does, and then asks that the robot arrive on `to`'s ground:
  /// following the terrain from `from`, it ends at `to`'s x/y on ground within edgeTolerance()
  /// of `to`'s (ground = z - sensor_height). A motion that arrives on another surface there (the
  /// deck above or below a node, issue 23) is kOccupied at fraction 1, its failure point the
  /// surface it arrived on. classifyMotion alone suits a target whose height the terrain
  /// decides (an extension towards a sampled point).
  MotionResult classifyEdge(const Vec3& from, const Vec3& to, double yaw = 0.0) const;
  /// How far (m) the ground a motion arrives on may lie from its end state's in classifyEdge:
  /// a step plus half a voxel, the classifier's own search band around a reference ground, so
  /// that a ground quantised to another voxel of one surface still counts as that surface.
  double edgeTolerance() const { return robot_.max_step + tolerance_; }

 private:
  struct Terrain {
    StateClass state;
    double ground_z;
    StateReason reason;
    double step;          // kStep: signed step height; kRoughTerrain: spread
    double spread = 0.0;  // height spread of the grounded columns (states not occupied)
  };
  Terrain terrainAt(double x, double y, double ref_ground_z) const;
  Terrain voxelTerrain(double x, double y, double ref_ground_z) const;
  bool slabObserved(double x, double y, double sensor_z) const;
  bool bodyNearOccupied(double x, double y, double ground_z) const;
  // The exact footprint's rim: true when a map column meeting the footprint disc holds an
  // occupied voxel in the body's heights whose part under the disc the evidence does not show
  // free (detail::columnSeenThrough).
  bool rimUnproven(double x, double y, double ground_z) const;
  CellState cell(const octomap::OcTreeKey& key) const;
  MotionResult sampleMotion(const Vec3& from, const Vec3& to, double yaw) const;
  // classifyAt, with the terrain evidence's body check left out when `evidence_body` is false
  // (sampleMotion runs it once for the whole motion instead).
  StateResult classifyState(double x, double y, double ref_ground_z, double yaw,
                            bool evidence_body) const;

  const OccupancyMap& map_;
  RobotConfig robot_;
  RobotCollision collision_;
  std::optional<Window> window_;
  // Radius of the footprint the voxel rules check (voxelCore: smaller with the exact footprint).
  double voxel_radius_;
  double motion_step_;
  double tolerance_;
  bool fast_paths_ = true;
  std::uint64_t id_;  // identifies the classifier to the per-thread motion memory
};

}  // namespace gg::map

#endif  // GG_MAP_STATE_CLASSIFIER_H_
