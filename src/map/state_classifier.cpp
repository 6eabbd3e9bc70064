#include "gg/map/state_classifier.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "cell_memo.h"
#include "drop_evidence.h"
#include "footprint_cells.h"
#include "motion_memory.h"

#include "gg/common/config_checks.h"
#include "gg/map/robot_footprint.h"

namespace gg::map {
namespace {

std::uint64_t nextClassifierId() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

}  // namespace

bool Window::contains(double x, double y) const {
  return std::abs(x - center.x()) <= half_extent.x() && std::abs(y - center.y()) <= half_extent.y();
}

StateClassifier::StateClassifier(const OccupancyMap& map, const RobotConfig& robot)
    : map_(map),
      robot_(robot),
      collision_(map.octree(), voxelCore(robot, map.config()), map.config().occupancy_threshold),
      voxel_radius_(voxelCore(robot, map.config()).footprintRadius()),
      motion_step_(0.5 * map.resolution()),
      tolerance_(0.5 * map.resolution()),
      id_(nextClassifierId()) {}

void StateClassifier::setMotionStep(double step) {
  ConfigChecker c("classifier");
  c.positive("motion_step", step);
  c.throwIfAny();
  motion_step_ = step;
}

namespace {

// The memo of the motion check running on this thread, or null outside classifyMotion.
thread_local detail::CellMemo* active_memo = nullptr;
// The memo of a MemoScope alive on this thread and the map it is for (null: none).
thread_local detail::CellMemo* scope_memo = nullptr;
thread_local const OccupancyMap* scope_map = nullptr;

// One solve's voxels: the dense box around the window, and 2^16 slots (1 MiB) for the rest,
// started over when three quarters full.
detail::CellMemo& solveMemo() {
  thread_local detail::CellMemo memo(16, /*reset_when_full=*/true, /*dense=*/true);
  return memo;
}

// Sets this thread's active memo for the lifetime of the object.
struct ActiveMemo {
  explicit ActiveMemo(detail::CellMemo* m) : previous(active_memo) { active_memo = m; }
  ~ActiveMemo() { active_memo = previous; }
  ActiveMemo(const ActiveMemo&) = delete;
  ActiveMemo& operator=(const ActiveMemo&) = delete;
  detail::CellMemo* previous;
};

}  // namespace

StateClassifier::MemoScope::MemoScope(const StateClassifier& classifier) {
  // Nested scopes, or a classifier with its fast paths off, keep the per-motion memo.
  if (scope_memo != nullptr || !classifier.fast_paths_) return;
  active_ = true;
  scope_memo = &solveMemo();
  scope_memo->reset();
  scope_map = &classifier.map_;
}

StateClassifier::MemoScope::~MemoScope() {
  if (!active_) return;
  scope_memo = nullptr;
  scope_map = nullptr;
}

// Inline: the column walks below call it for every voxel they look at, most of them hits in the
// memo's dense box.
inline CellState StateClassifier::cell(const octomap::OcTreeKey& key) const {
  if (active_memo == nullptr) return map_.cellState(key);
  return active_memo->get(key, [&] { return map_.cellState(key); });
}

StateClassifier::Terrain StateClassifier::terrainAt(double x, double y, double ref) const {
  const Terrain t = voxelTerrain(x, y, ref);
  const TerrainEvidence* evidence = map_.terrain();
  if (t.state == StateClass::kOccupied || evidence == nullptr) return t;
  // The voxels show floor (or no verdict); the rays' exact heights may still prove a drop within
  // the clearance of the footprint, which a voxel straddling the rim hides, or, where the voxels
  // show columns of different heights, a spread beyond the step limit that the half-voxel
  // tolerance lets through (a 0.4 m platform on a floor at 0.17 m is a 0.3 m voxel step).
  // With the exact footprint the voxels see only its core, so the rim's heights are the
  // evidence's alone: the spread rule always runs.
  const bool uneven =
      map_.config().exact_footprint || t.spread > 1e-9 || std::abs(t.ground_z - ref) > 1e-9;
  // A deck's slab between a pass over the floor below and the deck's floor (map frame, as the
  // octree): the storey below's ray, not a drop.
  const detail::SolidBetween slab = [this](double cx, double cy, double lo, double hi) {
    const octomap::OcTree& tree = *map_.octree();
    const octomap::key_type kx = tree.coordToKey(cx), ky = tree.coordToKey(cy);
    const int k_hi = tree.coordToKey(hi);
    for (int kz = tree.coordToKey(lo) + 1; kz < k_hi; ++kz) {
      const auto key = octomap::OcTreeKey(kx, ky, static_cast<octomap::key_type>(kz));
      if (cell(key) == CellState::kOccupied) return true;
    }
    return false;
  };
  const detail::EvidenceVerdict v =
      detail::evidenceVerdict(*evidence, x, y, robot_, map_.config().drop_clearance, t.ground_z,
                              map_.resolution(), uneven, slab, map_.config().step_shadows);
  if (v.reason != StateReason::kNone) {
    return {StateClass::kOccupied, t.ground_z, v.reason, v.spread};
  }
  return t;
}

StateClassifier::Terrain StateClassifier::voxelTerrain(double x, double y, double ref) const {
  const octomap::OcTree& tree = *map_.octree();
  const double half = 0.5 * map_.resolution();
  const double reach = robot_.max_step + tolerance_;
  const octomap::key_type kz_top = tree.coordToKey(ref + reach);
  const octomap::key_type kz_bottom = tree.coordToKey(ref - reach);
  int columns = 0, grounded = 0;
  bool drop = false;
  double lo = 1e300, hi = -1e300;
  detail::forEachFootprintColumn(
      tree, x, y, voxel_radius_, [&](octomap::key_type kx, octomap::key_type ky) {
        if (drop) return;
        ++columns;
        bool saw_unknown = false;
        for (int kz = kz_top; kz >= static_cast<int>(kz_bottom); --kz) {
          const auto key = octomap::OcTreeKey(kx, ky, static_cast<octomap::key_type>(kz));
          const CellState s = cell(key);
          if (s == CellState::kOccupied) {
            // The ground is the top face of the highest occupied voxel: the quantised ground of
            // ground_level.h, which insertRobotFootprint and the sensor placement also use.
            const double top = tree.keyToCoord(static_cast<octomap::key_type>(kz)) + half;
            lo = std::min(lo, top);
            hi = std::max(hi, top);
            ++grounded;
            return;
          }
          // Unknown cells above the floor do not hide an observed floor below them (the LiDAR's
          // blind zone near the robot), so the search goes on.
          saw_unknown = saw_unknown || s == CellState::kUnknown;
        }
        // Observed free down to below the step limit: a ditch or a drop, a negative obstacle.
        if (!saw_unknown) drop = true;
      });
  if (drop) return {StateClass::kOccupied, ref, StateReason::kDrop, 0.0};
  const int needed = std::max(1, static_cast<int>(std::ceil(robot_.min_floor_support * columns)));
  if (grounded < needed) {
    if (robot_.unobserved_floor == RobotConfig::UnobservedFloor::kFrontier) {
      return {StateClass::kUnknown, grounded > 0 ? hi : ref, StateReason::kFloorUnobserved, 0.0,
              grounded > 0 ? hi - lo : 0.0};
    }
    // DSVP-style optimism: unobserved floor is level with the observed part, or the reference.
    if (grounded == 0) return {StateClass::kFree, ref, StateReason::kNone, 0.0};
  }
  if (robot_.terrainTooRough(hi - lo, tolerance_)) {
    return {StateClass::kOccupied, hi, StateReason::kRoughTerrain, hi - lo};
  }
  if (std::abs(hi - ref) > reach) return {StateClass::kOccupied, hi, StateReason::kStep, hi - ref};
  return {StateClass::kFree, hi, StateReason::kNone, 0.0, hi - lo};
}

bool StateClassifier::bodyNearOccupied(double x, double y, double ground_z) const {
  if (!fast_paths_) return true;
  const octomap::OcTree& tree = *map_.octree();
  // Every voxel that can overlap the body: columns meeting the footprint disc (the box's
  // circumscribed disc at any yaw) times the keys of the body's height range, faces included.
  const double z0 = ground_z + robot_.ground_clearance;
  const octomap::key_type kz0 = tree.coordToKey(z0);
  const octomap::key_type kz1 = tree.coordToKey(z0 + robot_.body_height);
  bool near = false;
  detail::forEachFootprintColumn(
      tree, x, y, voxel_radius_, [&](octomap::key_type kx, octomap::key_type ky) {
        for (octomap::key_type kz = kz0; !near && kz <= kz1; ++kz) {
          near = cell(octomap::OcTreeKey(kx, ky, kz)) == CellState::kOccupied;
        }
      });
  return near;
}

bool StateClassifier::rimUnproven(double x, double y, double ground_z) const {
  const TerrainEvidence* evidence = map_.terrain();
  if (!map_.config().exact_footprint || evidence == nullptr) return false;
  const octomap::OcTree& tree = *map_.octree();
  const double half = 0.5 * map_.resolution();
  const double r = robot_.footprintRadius();
  const octomap::key_type kz0 = tree.coordToKey(ground_z + robot_.ground_clearance);
  const octomap::key_type kz1 =
      tree.coordToKey(ground_z + robot_.ground_clearance + robot_.body_height);
  double top = std::numeric_limits<double>::quiet_NaN();  // found on the first occupied column
  bool unproven = false;
  detail::forEachFootprintColumn(tree, x, y, r, [&](octomap::key_type kx, octomap::key_type ky) {
    if (unproven) return;
    bool occupied = false;
    for (octomap::key_type kz = kz0; !occupied && kz <= kz1; ++kz) {
      occupied = cell(octomap::OcTreeKey(kx, ky, kz)) == CellState::kOccupied;
    }
    if (!occupied) return;
    if (std::isnan(top)) {
      top = detail::evidenceFloor(*evidence, x, y, robot_, ground_z, map_.resolution()) +
            robot_.ground_clearance + robot_.body_height;
    }
    const double cx = tree.keyToCoord(kx), cy = tree.keyToCoord(ky);
    unproven = !detail::columnSeenThrough(*evidence, Vec2(cx - half, cy - half),
                                          Vec2(cx + half, cy + half), x, y, r, top);
  });
  return unproven;
}

bool StateClassifier::slabObserved(double x, double y, double sensor_z) const {
  const octomap::OcTree& tree = *map_.octree();
  const octomap::key_type kz0 = tree.coordToKey(sensor_z - robot_.observed_half_height);
  const octomap::key_type kz1 = tree.coordToKey(sensor_z + robot_.observed_half_height);
  bool observed = true;
  detail::forEachFootprintColumn(
      tree, x, y, voxel_radius_, [&](octomap::key_type kx, octomap::key_type ky) {
        for (octomap::key_type kz = kz0; observed && kz <= kz1; ++kz) {
          observed = cell(octomap::OcTreeKey(kx, ky, kz)) != CellState::kUnknown;
        }
      });
  return observed;
}

StateResult StateClassifier::classifyAt(double x, double y, double ref_ground_z, double yaw) const {
  return classifyState(x, y, ref_ground_z, yaw, /*evidence_body=*/true);
}

StateResult StateClassifier::classifyState(double x, double y, double ref_ground_z, double yaw,
                                           bool evidence_body) const {
  StateResult out;
  out.ground_z = ref_ground_z;
  out.position = Vec3(x, y, ref_ground_z + robot_.sensor_height);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(ref_ground_z) ||
      !map_.addressable(out.position)) {
    out.state = StateClass::kOccupied;
    out.reason = StateReason::kNotAddressable;
    return out;
  }
  if (window_ && !window_->contains(x, y)) {
    out.state = StateClass::kOutsideWindow;
    out.reason = StateReason::kOutsideWindow;
    return out;
  }
  // Every octree query below is in the map frame; results go back to world coordinates.
  const Vec3& o = map_.frameOrigin();
  const double lx = x - o.x(), ly = y - o.y();
  const Terrain terrain = terrainAt(lx, ly, ref_ground_z - o.z());
  out.ground_z = terrain.ground_z + o.z();
  out.position.z() = out.ground_z + robot_.sensor_height;
  if (terrain.state == StateClass::kOccupied) {
    out.state = StateClass::kOccupied;
    out.reason = terrain.reason;
    out.step_m = terrain.step;
    if (terrain.reason == StateReason::kRoughTerrain) {
      out.slope_deg = robot_.slopeDeg(terrain.step, tolerance_);
    }
    return out;
  }
  const double body_z = terrain.ground_z + robot_.ground_clearance + 0.5 * robot_.body_height;
  // FCL decides every collision; the voxel broad phase only skips the call when no occupied
  // voxel meets the body's bounding cylinder (most states in open space).
  // The terrain evidence then sees surfaces at 0.1 m that a voxel straddling them lost.
  const TerrainEvidence* evidence = map_.terrain();
  if ((bodyNearOccupied(lx, ly, terrain.ground_z) &&
       collision_.collides(Vec3(lx, ly, body_z), yaw)) ||
      (evidence_body && evidence != nullptr &&
       detail::evidenceBodyHit(*evidence, lx, ly, robot_, terrain.ground_z, map_.resolution())) ||
      rimUnproven(lx, ly, terrain.ground_z)) {
    out.state = StateClass::kOccupied;
    out.reason = StateReason::kBodyCollision;
    out.body_center = Vec3(x, y, body_z + o.z());
    return out;
  }
  if (terrain.state == StateClass::kUnknown) {
    out.state = StateClass::kUnknown;
    out.reason = terrain.reason;
    return out;
  }
  if (!slabObserved(lx, ly, terrain.ground_z + robot_.sensor_height)) {
    out.state = StateClass::kUnknown;
    out.reason = StateReason::kSlabUnobserved;
    return out;
  }
  out.state = StateClass::kFree;
  return out;
}

StateResult StateClassifier::classify(const Vec3& p, double yaw) const {
  const bool scoped = scope_memo != nullptr && scope_map == &map_;
  const ActiveMemo activate(scoped ? scope_memo : active_memo);
  return classifyAt(p.x(), p.y(), p.z() - robot_.sensor_height, yaw);
}

MotionResult StateClassifier::classifyMotion(const Vec3& from, const Vec3& to, double yaw) const {
  // Remembered only where the window cannot decide a sample: both ends strictly inside it (the
  // window is a box, so every sample between them is too), and finite.
  const auto inside = [this](const Vec3& p) {
    return !window_ || (std::abs(p.x() - window_->center.x()) < window_->half_extent.x() - 1e-6 &&
                        std::abs(p.y() - window_->center.y()) < window_->half_extent.y() - 1e-6);
  };
  const bool remember = fast_paths_ && from.allFinite() && to.allFinite() && std::isfinite(yaw) &&
                        inside(from) && inside(to) && map_.addressable(from) &&
                        map_.addressable(to);
  if (!remember) return sampleMotion(from, to, yaw);
  detail::MotionMemory& memory = detail::motionMemory();
  if (memory.owner != id_ || memory.tree != map_.octree().get() ||
      memory.forget != map_.forgetRevision()) {
    memory.motions.clear();
    memory.owner = id_;
    memory.tree = map_.octree().get();
    memory.forget = map_.forgetRevision();
  }
  const detail::MotionKey key{{detail::bitsOf(from.x()), detail::bitsOf(from.y()),
                               detail::bitsOf(from.z()), detail::bitsOf(to.x()),
                               detail::bitsOf(to.y()), detail::bitsOf(to.z()), detail::bitsOf(yaw),
                               detail::bitsOf(motion_step_)}};
  const auto it = memory.motions.find(key);
  if (it != memory.motions.end()) {
    // Every voxel a sample reads lies in a column meeting its footprint disc, within the
    // footprint radius (plus a voxel) of the segment; the terrain evidence it reads lies within
    // the drop clearance (plus a cell) beyond the footprint.
    double reach = map_.resolution();
    if (map_.terrain() != nullptr) {
      reach = std::max(reach, map_.config().drop_clearance + map_.terrain()->resolution());
    }
    const double m = robot_.footprintRadius() + reach;
    const Vec2 lo = from.head<2>().cwiseMin(to.head<2>()).array() - m;
    const Vec2 hi = from.head<2>().cwiseMax(to.head<2>()).array() + m;
    if (map_.lastChange(lo, hi) <= it->second.second) return it->second.first;
    // The map changed under it: the fresh result replaces the remembered one in place.
    it->second = {sampleMotion(from, to, yaw), map_.revision()};
    return it->second.first;
  }
  const MotionResult out = sampleMotion(from, to, yaw);
  if (memory.motions.size() >= detail::MotionMemory::kMaxMotions) memory.motions.clear();
  memory.motions.emplace(key, std::make_pair(out, map_.revision()));
  return out;
}

MotionResult StateClassifier::classifyEdge(const Vec3& from, const Vec3& to, double yaw) const {
  MotionResult out = classifyMotion(from, to, yaw);
  if (out.state != StateClass::kFree || !std::isfinite(to.z()) ||
      std::abs(out.last_valid.z() - to.z()) <= edgeTolerance()) {
    return out;
  }
  out.state = StateClass::kOccupied;
  out.fraction = 1.0;
  out.failure_point = out.last_valid;
  return out;
}

MotionResult StateClassifier::sampleMotion(const Vec3& from, const Vec3& to, double yaw) const {
  // The map does not change during the call (see the class comment), so the samples share one
  // memo of voxel states; it lives on this thread and is reset for every motion.
  // Inside a MemoScope for this map, the motions of the whole solve share the scope's memo.
  thread_local detail::CellMemo memo(11, /*reset_when_full=*/false);
  const bool scoped = scope_memo != nullptr && scope_map == &map_;
  if (!scoped) memo.reset();
  const ActiveMemo activate(scoped ? scope_memo : fast_paths_ ? &memo : nullptr);
  MotionResult out;
  const double length = (to - from).head<2>().norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / motion_step_)));
  double ref = from.z() - robot_.sensor_height;
  out.last_valid = from;
  out.last_valid_fraction = 0.0;
  out.state = StateClass::kFree;
  out.fraction = 1.0;
  // The terrain evidence's body check runs once over the cells along the whole motion, and per
  // sample only where that pass finds a return a body may meet: the samples' discs overlap, so
  // per sample it read each cell about four times. It applies to the samples the voxels call
  // free and to a first unknown one (unknown ranks below occupied).
  const TerrainEvidence* evidence = map_.terrain();
  const bool deferred = evidence != nullptr && !evidence->empty() && fast_paths_;
  struct Sample {
    Vec3 position;  // world frame
    double t;
  };
  thread_local std::vector<Sample> samples;  // grown once per thread: no allocation per motion
  samples.clear();
  // Sample 0 is the start state itself: a motion out of an invalid state is invalid.
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Vec2 xy = from.head<2>() + t * (to - from).head<2>();
    const StateResult s = classifyState(xy.x(), xy.y(), ref, yaw, !deferred);
    if (deferred && (s.state == StateClass::kFree || s.state == StateClass::kUnknown)) {
      samples.push_back({s.position, t});
    }
    if (s.state != StateClass::kFree) {
      out.state = s.state;
      out.fraction = t;
      out.failure_point = s.position;
      break;
    }
    ref = s.ground_z;
    out.last_valid = s.position;
    out.last_valid_fraction = t;
  }
  if (out.state == StateClass::kFree) out.failure_point = out.last_valid;
  if (samples.empty()) return out;
  // Every sample lies on the segment; map frame from here.
  const Vec3& o = map_.frameOrigin();
  double g_min = std::numeric_limits<double>::infinity(), g_max = -g_min;
  for (const Sample& p : samples) {
    g_min = std::min(g_min, p.position.z() - robot_.sensor_height - o.z());
    g_max = std::max(g_max, p.position.z() - robot_.sensor_height - o.z());
  }
  const Vec2 a = samples.front().position.head<2>() - o.head<2>();
  const Vec2 b = samples.back().position.head<2>() - o.head<2>();
  if (!detail::evidenceBodyMayHitAlong(*evidence, a, b, robot_, g_min, g_max, map_.resolution())) {
    return out;
  }
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec3& p = samples[k].position;
    if (!detail::evidenceBodyHit(*evidence, p.x() - o.x(), p.y() - o.y(), robot_,
                                 p.z() - robot_.sensor_height - o.z(), map_.resolution())) {
      continue;
    }
    out.state = StateClass::kOccupied;
    out.fraction = samples[k].t;
    out.failure_point = p;
    out.last_valid = k > 0 ? samples[k - 1].position : from;
    out.last_valid_fraction = k > 0 ? samples[k - 1].t : 0.0;
    break;
  }
  return out;
}

}  // namespace gg::map
