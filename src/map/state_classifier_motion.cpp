#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cell_memo.h"
#include "classifier_memos.h"
#include "drop_evidence.h"
#include "motion_memory.h"

#include "gg/map/state_classifier.h"

// StateClassifier's motion checks (the state checks and the terrain rules are in
// state_classifier.cpp): the sampling of a motion along the terrain, the per-thread memory of
// motions, and the arrival rule of classifyEdge.

namespace gg::map {

StateResult StateClassifier::classify(const Vec3& p, double yaw) const {
  const bool scoped = detail::scope_memo != nullptr && detail::scope_map == &map_;
  const detail::ActiveMemo activate(scoped ? detail::scope_memo : detail::active_memo);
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
  const bool scoped = detail::scope_memo != nullptr && detail::scope_map == &map_;
  if (!scoped) memo.reset();
  const detail::ActiveMemo activate(scoped ? detail::scope_memo : fast_paths_ ? &memo : nullptr);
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
