#include "gg/map/state_classifier.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "cell_memo.h"
#include "classifier_memos.h"
#include "drop_evidence.h"
#include "footprint_cells.h"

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

using detail::active_memo;
using detail::scope_map;
using detail::scope_memo;

// One solve's voxels: the dense box around the window, and 2^16 slots (1 MiB) for the rest,
// started over when three quarters full.
detail::CellMemo& solveMemo() {
  thread_local detail::CellMemo memo(16, /*reset_when_full=*/true, /*dense=*/true);
  return memo;
}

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

}  // namespace gg::map
