#include "drop_evidence.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gg::map::detail {
namespace {

constexpr double kFace = 1e-3;  // heights on a voxel's faces belong to it

// Calls fn(cell) for every cell of `e` whose centre lies within `radius` of (x, y).
template <typename Fn>
void forEachCellWithin(const TerrainEvidence& e, double x, double y, double radius, Fn&& fn) {
  const std::int64_t ix0 = e.index(x - radius), ix1 = e.index(x + radius);
  const std::int64_t iy0 = e.index(y - radius), iy1 = e.index(y + radius);
  const double r2 = radius * radius;
  for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
    const double dx = e.centre(ix) - x;
    for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
      const double dy = e.centre(iy) - y;
      if (dx * dx + dy * dy <= r2) fn(e.at(ix, iy));
    }
  }
}

// The band of heights the voxel search can have quantised to `ground`: it reaches max_step plus
// half a voxel below the reference, and the exact heights lie down to a voxel below a voxel top.
double bandBottom(double ground, double voxel, double max_step) {
  return ground - max_step - 1.5 * voxel - kFace;
}

bool dropNear(const TerrainEvidence& e, double x, double y, double footprint, double radius,
              double ground, double voxel, double max_step) {
  // No pass below the floor anywhere near: the common case, decided from the tiles alone (the
  // floor found below is at most ground + kFace).
  const Vec2 lo(x - radius, y - radius), hi(x + radius, y + radius);
  if (e.lowestPass(lo, hi) >= ground + kFace - kDropEvidenceDepth) return false;
  // The floor the robot stands on: the returns under its own footprint. The quantised ground is
  // the highest voxel top under the footprint, which may belong to a platform whose edge the
  // footprint only touches, and the cells at an obstacle's foot hold returns on its side above
  // the floor (a planter's side at 0.1-0.3 m made its neighbours, passed over at 5 cm, a drop):
  // the lower quartile is the floor the footprint mostly stands on.
  // One buffer per thread, grown once: no allocation per state.
  thread_local std::vector<float> floor_hits;
  floor_hits.clear();
  const double bottom = bandBottom(ground, voxel, max_step);
  forEachCellWithin(e, x, y, footprint, [&](const TerrainEvidence::Cell& c) {
    if (c.hit_min >= bottom && c.hit_min <= ground + kFace) floor_hits.push_back(c.hit_min);
  });
  if (floor_hits.size() < 3) return false;
  const auto mid = floor_hits.begin() + static_cast<std::ptrdiff_t>(floor_hits.size() / 4);
  std::nth_element(floor_hits.begin(), mid, floor_hits.end());
  const double floor_z = *mid;
  bool drop = false;
  forEachCellWithin(e, x, y, radius, [&](const TerrainEvidence::Cell& c) {
    if (drop || !(c.pass_min < floor_z - kDropEvidenceDepth)) return;
    // A return within a step below the floor is ground the robot may step down to (the lower
    // side of a small step, seen once the ray that passed over the edge's shadow hit it).
    const bool floor_seen = c.hit_min >= floor_z - max_step - kDropEvidenceDepth &&
                            c.hit_min <= floor_z + kDropEvidenceDepth;
    drop = !floor_seen;
  });
  return drop;
}

}  // namespace

EvidenceVerdict evidenceVerdict(const TerrainEvidence& evidence, double x, double y,
                                const RobotConfig& robot, double clearance, double ground,
                                double voxel, bool uneven) {
  EvidenceVerdict out;
  if (evidence.empty()) return out;
  const double footprint = robot.footprintRadius();
  if (dropNear(evidence, x, y, footprint, footprint + clearance, ground, voxel, robot.max_step)) {
    out.reason = StateReason::kDrop;
    return out;
  }
  if (!uneven) return out;
  const double bottom = bandBottom(ground, voxel, robot.max_step);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  forEachCellWithin(evidence, x, y, footprint, [&](const TerrainEvidence::Cell& c) {
    if (c.hit_min < bottom || c.hit_min > ground + kFace) return;
    lo = std::min(lo, c.hit_min);
    hi = std::max(hi, c.hit_min);
  });
  if (hi > lo && robot.terrainTooRough(hi - lo, kDropEvidenceDepth)) {
    out.reason = StateReason::kRoughTerrain;
    out.spread = hi - lo;
  }
  return out;
}

}  // namespace gg::map::detail
