#include "gg/map/state_classifier.h"

#include <algorithm>
#include <cmath>

#include "gg/common/config_checks.h"

namespace gg::map {
namespace {

// Squared distance from a point to an axis-aligned square cell given by its centre.
double squaredDistanceToCell(double x, double y, double cx, double cy, double half) {
  const double dx = std::max(0.0, std::abs(x - cx) - half);
  const double dy = std::max(0.0, std::abs(y - cy) - half);
  return dx * dx + dy * dy;
}

}  // namespace

const char* toString(StateClass c) {
  switch (c) {
    case StateClass::kFree:
      return "free";
    case StateClass::kOccupied:
      return "occupied";
    case StateClass::kUnknown:
      return "unknown";
    case StateClass::kOutsideWindow:
      return "outside_window";
  }
  return "invalid";
}

bool Window::contains(double x, double y) const {
  return std::abs(x - center.x()) <= half_extent.x() && std::abs(y - center.y()) <= half_extent.y();
}

StateClassifier::StateClassifier(const OccupancyMap& map, const RobotConfig& robot)
    : map_(map),
      robot_(robot),
      collision_(map.octree(), robot, map.config().occupancy_threshold),
      motion_step_(0.5 * map.resolution()),
      tolerance_(0.5 * map.resolution()) {}

void StateClassifier::setMotionStep(double step) {
  ConfigChecker c("classifier");
  c.positive("motion_step", step);
  c.throwIfAny();
  motion_step_ = step;
}

StateClassifier::Terrain StateClassifier::terrainAt(double x, double y, double ref) const {
  const octomap::OcTree& tree = *map_.octree();
  const double res = map_.resolution();
  const double half = 0.5 * res;
  const double r = robot_.footprintRadius();
  const double reach = robot_.max_step + tolerance_;
  const octomap::key_type kx0 = tree.coordToKey(x - r), kx1 = tree.coordToKey(x + r);
  const octomap::key_type ky0 = tree.coordToKey(y - r), ky1 = tree.coordToKey(y + r);
  const octomap::key_type kz_top = tree.coordToKey(ref + reach);
  const octomap::key_type kz_bottom = tree.coordToKey(ref - reach);
  int columns = 0, grounded = 0;
  double lo = 1e300, hi = -1e300;
  for (octomap::key_type kx = kx0; kx <= kx1; ++kx) {
    const double cx = tree.keyToCoord(kx);
    for (octomap::key_type ky = ky0; ky <= ky1; ++ky) {
      const double cy = tree.keyToCoord(ky);
      if (squaredDistanceToCell(x, y, cx, cy, half) > r * r) continue;
      ++columns;
      bool saw_unknown = false, found = false;
      for (int kz = kz_top; kz >= static_cast<int>(kz_bottom); --kz) {
        const auto key = octomap::OcTreeKey(kx, ky, static_cast<octomap::key_type>(kz));
        const CellState s = map_.cellState(key);
        if (s == CellState::kOccupied) {
          const double top = tree.keyToCoord(static_cast<octomap::key_type>(kz)) + half;
          lo = std::min(lo, top);
          hi = std::max(hi, top);
          found = true;
          break;
        }
        // Unknown cells above the floor do not hide an observed floor below them (the LiDAR's
        // blind zone near the robot), so the search goes on.
        saw_unknown = saw_unknown || s == CellState::kUnknown;
      }
      if (found) {
        ++grounded;
      } else if (!saw_unknown) {
        // Observed free down to below the step limit: a ditch or a drop, a negative obstacle.
        return {StateClass::kOccupied, ref};
      }
    }
  }
  const int needed = std::max(1, static_cast<int>(std::ceil(robot_.min_floor_support * columns)));
  if (grounded < needed) {
    if (robot_.unobserved_floor == RobotConfig::UnobservedFloor::kFrontier) {
      return {StateClass::kUnknown, grounded > 0 ? hi : ref};
    }
    // DSVP-style optimism: unobserved floor is level with the observed part, or the reference.
    if (grounded == 0) return {StateClass::kFree, ref};
  }
  if (robot_.terrainTooRough(hi - lo, tolerance_)) return {StateClass::kOccupied, hi};
  if (std::abs(hi - ref) > reach) return {StateClass::kOccupied, hi};
  return {StateClass::kFree, hi};
}

bool StateClassifier::slabObserved(double x, double y, double sensor_z) const {
  const octomap::OcTree& tree = *map_.octree();
  const double half = 0.5 * map_.resolution();
  const double r = robot_.footprintRadius();
  const octomap::key_type kx0 = tree.coordToKey(x - r), kx1 = tree.coordToKey(x + r);
  const octomap::key_type ky0 = tree.coordToKey(y - r), ky1 = tree.coordToKey(y + r);
  const octomap::key_type kz0 = tree.coordToKey(sensor_z - robot_.observed_half_height);
  const octomap::key_type kz1 = tree.coordToKey(sensor_z + robot_.observed_half_height);
  for (octomap::key_type kx = kx0; kx <= kx1; ++kx) {
    const double cx = tree.keyToCoord(kx);
    for (octomap::key_type ky = ky0; ky <= ky1; ++ky) {
      if (squaredDistanceToCell(x, y, cx, tree.keyToCoord(ky), half) > r * r) continue;
      for (octomap::key_type kz = kz0; kz <= kz1; ++kz) {
        if (map_.cellState(octomap::OcTreeKey(kx, ky, kz)) == CellState::kUnknown) return false;
      }
    }
  }
  return true;
}

StateResult StateClassifier::classifyAt(double x, double y, double ref_ground_z, double yaw) const {
  StateResult out;
  out.ground_z = ref_ground_z;
  out.position = Vec3(x, y, ref_ground_z + robot_.sensor_height);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(ref_ground_z)) {
    out.state = StateClass::kOccupied;
    return out;
  }
  if (window_ && !window_->contains(x, y)) {
    out.state = StateClass::kOutsideWindow;
    return out;
  }
  const Terrain terrain = terrainAt(x, y, ref_ground_z);
  out.ground_z = terrain.ground_z;
  out.position.z() = terrain.ground_z + robot_.sensor_height;
  if (terrain.state == StateClass::kOccupied) {
    out.state = StateClass::kOccupied;
    return out;
  }
  const Vec3 body(x, y, terrain.ground_z + robot_.ground_clearance + 0.5 * robot_.body_height);
  if (collision_.collides(body, yaw)) {
    out.state = StateClass::kOccupied;
    return out;
  }
  if (terrain.state == StateClass::kUnknown || !slabObserved(x, y, out.position.z())) {
    out.state = StateClass::kUnknown;
    return out;
  }
  out.state = StateClass::kFree;
  return out;
}

StateResult StateClassifier::classify(const Vec3& p, double yaw) const {
  return classifyAt(p.x(), p.y(), p.z() - robot_.sensor_height, yaw);
}

MotionResult StateClassifier::classifyMotion(const Vec3& from, const Vec3& to, double yaw) const {
  MotionResult out;
  const double length = (to - from).head<2>().norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / motion_step_)));
  double ref = from.z() - robot_.sensor_height;
  out.last_valid = from;
  out.last_valid_fraction = 0.0;
  // Sample 0 is the start state itself: a motion out of an invalid state is invalid.
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Vec2 xy = from.head<2>() + t * (to - from).head<2>();
    const StateResult s = classifyAt(xy.x(), xy.y(), ref, yaw);
    if (s.state != StateClass::kFree) {
      out.state = s.state;
      out.fraction = t;
      out.failure_point = s.position;
      return out;
    }
    ref = s.ground_z;
    out.last_valid = s.position;
    out.last_valid_fraction = t;
  }
  out.state = StateClass::kFree;
  out.fraction = 1.0;
  out.failure_point = out.last_valid;
  return out;
}

}  // namespace gg::map
