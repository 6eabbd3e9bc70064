#include "drop_evidence.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace gg::map::detail {
namespace {

constexpr double kFace = 1e-3;  // heights on a voxel's faces belong to it

// Calls fn(cell, centre x, centre y) for every cell of `e` whose centre lies within `radius` of
// (x, y).
template <typename Fn>
void forEachCellWithin(const TerrainEvidence& e, double x, double y, double radius, Fn&& fn) {
  const std::int64_t ix0 = e.index(x - radius), ix1 = e.index(x + radius);
  const std::int64_t iy0 = e.index(y - radius), iy1 = e.index(y + radius);
  const double r2 = radius * radius;
  for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
    const double dx = e.centre(ix) - x;
    for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
      const double dy = e.centre(iy) - y;
      if (dx * dx + dy * dy <= r2) fn(e.at(ix, iy), e.centre(ix), e.centre(iy));
    }
  }
}

// The band of heights the voxel search can have quantised to `ground`: it reaches max_step plus
// half a voxel below the reference, and the exact heights lie down to a voxel below a voxel top.
double bandBottom(double ground, double voxel, double max_step) {
  return ground - max_step - 1.5 * voxel - kFace;
}

// The lower quartile of `hits` (reordered); none with fewer than three.
std::optional<double> lowerQuartile(std::vector<float>& hits) {
  if (hits.size() < 3) return std::nullopt;
  const auto q = hits.begin() + static_cast<std::ptrdiff_t>(hits.size() / 4);
  std::nth_element(hits.begin(), q, hits.end());
  return *q;
}

// The floor the robot stands on: the lower quartile of the lowest returns under its own
// footprint within the voxel search's reach below `ground`; none with fewer than three. The
// quantised ground is the highest voxel top under the footprint, which may belong to a platform
// whose edge the footprint only touches, and the cells at an obstacle's foot hold returns on its
// side above the floor (a planter's side at 0.1-0.3 m made its neighbours, passed over at 5 cm, a
// drop): the lower quartile is the floor the footprint mostly stands on.
std::optional<double> footprintFloor(const TerrainEvidence& e, double x, double y, double footprint,
                                     double ground, double voxel, double max_step) {
  // One buffer per thread, grown once: no allocation per state.
  thread_local std::vector<float> floor_hits;
  floor_hits.clear();
  const double bottom = bandBottom(ground, voxel, max_step);
  forEachCellWithin(e, x, y, footprint, [&](const TerrainEvidence::Cell& c, double, double) {
    if (c.hit_min >= bottom && c.hit_min <= ground + kFace) floor_hits.push_back(c.hit_min);
  });
  return lowerQuartile(floor_hits);
}

// True when a cell whose centre lies within stepShadowReach(max_step) of the cell centred at
// (cx, cy) holds a return within a step below the floor `floor_z` and no higher than `pass`, the
// ray's height over that cell: the lower side of a step down, which the rays reached beyond the
// shadow its edge casts on the cell.
// Runs only for a cell passed below the floor that holds no return within a step below it (it
// may hold a deeper one: a cell whose own return shows a drop is excused too when the lower
// side lies within reach, which the rule's tests do not separate).
bool lowerSideSeen(const TerrainEvidence& e, double cx, double cy, float pass, double floor_z,
                   double max_step) {
  const double lo = floor_z - max_step - kDropEvidenceDepth, hi = pass + kDropEvidenceDepth;
  bool seen = false;
  forEachCellWithin(e, cx, cy, stepShadowReach(max_step),
                    [&](const TerrainEvidence::Cell& c, double, double) {
                      seen = seen || (c.hit_min >= lo && c.hit_min <= hi);
                    });
  return seen;
}

// The ground the ground truth reads in a cell holding a riser: a run of return bins that rises
// from the cell's lowest return to just under its lowest pass (a ray grazed the riser's top) is
// a surface's rise that ends there, and the bottom of the run's last bin lies within a bin of
// its top (a lower bound, so a step the robot may climb never reads higher than it is). A cell
// passed over no lower than well above its returns, or whose run rises higher than a step and
// two bins (a wall's foot, an obstacle's side, a platform's edge, which the other rules judge),
// keeps its lowest return, as does a cell without such a run.
double riserTop(const TerrainEvidence& e, const TerrainEvidence::Cell& c, double cx, double cy,
                double max_step) {
  // A run needs two adjacent return bins; without any pair the cell keeps its lowest return
  // whatever its first bin: the common case, decided from the bits alone (the tile lookup and
  // the division below were the hottest lines of evidenceVerdict, the loop's hottest function
  // on the garage; BM_Explore/2/0: tree 114 -> 92.5 ms per iteration, medians of 3).
  if ((c.hit_bins & (c.hit_bins >> 1)) == 0) return c.hit_min;
  const std::int64_t ix = e.index(cx), iy = e.index(cy);
  const double bin0 = e.binBottom(ix, iy, 0);
  if (std::isnan(bin0) || !(c.pass_min < c.hit_min + 1.0)) return c.hit_min;
  const int first = static_cast<int>(std::floor((c.hit_min - bin0) / TerrainEvidence::kBin));
  if (first < 0 || first >= TerrainEvidence::kBins) return c.hit_min;
  int last = first;
  while (last + 1 < TerrainEvidence::kBins && ((c.hit_bins >> (last + 1)) & 1U) != 0) ++last;
  const double top = bin0 + last * TerrainEvidence::kBin;
  if (last == first || c.pass_min > top + 2.0 * TerrainEvidence::kBin ||
      top > c.hit_min + max_step + 2.0 * TerrainEvidence::kBin) {
    return c.hit_min;
  }
  return top;
}

bool dropNear(const TerrainEvidence& e, double x, double y, double footprint, double radius,
              double ground, double voxel, double max_step, const SolidBetween& solid_between,
              bool step_shadows) {
  // No pass below the floor anywhere near: the common case, decided from the tiles alone (the
  // floor found below is at most ground + kFace).
  const Vec2 lo(x - radius, y - radius), hi(x + radius, y + radius);
  if (e.lowestPass(lo, hi) >= ground + kFace - kDropEvidenceDepth) return false;
  const std::optional<double> floor = footprintFloor(e, x, y, footprint, ground, voxel, max_step);
  if (!floor) return false;
  const double floor_z = *floor;
  bool drop = false;
  forEachCellWithin(e, x, y, radius, [&](const TerrainEvidence::Cell& c, double cx, double cy) {
    if (drop || !(c.pass_min < floor_z - kDropEvidenceDepth)) return;
    // A return within a step below the floor is ground the robot may step down to (the lower
    // side of a small step, seen once the ray that passed over the edge's shadow hit it).
    const bool floor_seen = c.hit_min >= floor_z - max_step - kDropEvidenceDepth &&
                            c.hit_min <= floor_z + kDropEvidenceDepth;
    if (floor_seen) return;
    // A pass under a slab is the storey below's (the garage's middle deck beside the ramp's top
    // read as a drop from the ground floor's passes).
    if (solid_between && solid_between(cx, cy, c.pass_min, floor_z)) return;
    drop = !(step_shadows && lowerSideSeen(e, cx, cy, c.pass_min, floor_z, max_step));
  });
  return drop;
}

// Returns up to a step (plus half a cell, the step the ground truth accepts) above the floor are
// ground the robot may stand on, not its body's; above the clearance they are the body's.
double bodyBottom(const RobotConfig& robot, const TerrainEvidence& evidence) {
  return std::max(robot.ground_clearance, robot.max_step) + 0.5 * evidence.resolution();
}
double bodyTop(const RobotConfig& robot) { return robot.ground_clearance + robot.body_height; }

// The floor lies at or above the lowest floor return (or the quantised ground `ground_min`,
// where it is lower or no floor return was found) and at most at `ground_max`: the widest band
// the body's heights can take.
bool mayHit(const TerrainEvidence::DiscReturns& under, const RobotConfig& robot,
            const TerrainEvidence& evidence, double ground_min, double ground_max) {
  const double lowest =
      under.floor_count > 0 ? std::min<double>(under.floor_min, ground_min) : ground_min;
  return under.inBand(lowest + bodyBottom(robot, evidence), ground_max + kFace + bodyTop(robot));
}

}  // namespace

EvidenceVerdict evidenceVerdict(const TerrainEvidence& evidence, double x, double y,
                                const RobotConfig& robot, double clearance, double ground,
                                double voxel, bool uneven, const SolidBetween& solid_between,
                                bool step_shadows) {
  EvidenceVerdict out;
  if (evidence.empty()) return out;
  const double footprint = robot.footprintRadius();
  if (dropNear(evidence, x, y, footprint, footprint + clearance, ground, voxel, robot.max_step,
               solid_between, step_shadows)) {
    out.reason = StateReason::kDrop;
    return out;
  }
  if (!uneven) return out;
  const double bottom = bandBottom(ground, voxel, robot.max_step);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  forEachCellWithin(
      evidence, x, y, footprint, [&](const TerrainEvidence::Cell& c, double cx, double cy) {
        if (c.hit_min < bottom || c.hit_min > ground + kFace) return;
        lo = std::min<double>(lo, c.hit_min);
        hi = std::max(hi, std::min(riserTop(evidence, c, cx, cy, robot.max_step), ground + kFace));
      });
  if (hi > lo && robot.terrainTooRough(hi - lo, kDropEvidenceDepth)) {
    out.reason = StateReason::kRoughTerrain;
    out.spread = hi - lo;
  }
  return out;
}

bool evidenceBodyHit(const TerrainEvidence& evidence, double x, double y, const RobotConfig& robot,
                     double ground, double voxel) {
  if (evidence.empty()) return false;
  // One pass over the cells under the footprint gathers their return bins and the lowest of
  // the footprint's floor returns; no return in the widest band is the common case, decided
  // without the floor.
  const double footprint = robot.footprintRadius();
  const TerrainEvidence::DiscReturns under = evidence.returnsUnder(
      Vec2(x, y), footprint, bandBottom(ground, voxel, robot.max_step), ground + kFace);
  if (!mayHit(under, robot, evidence, ground, ground)) return false;
  // The body rides on the exact floor where the returns show it (as evidenceVerdict's): on a
  // floor at 0.17 m the quantised ground is 0.3 m, and a body placed there passed over a
  // railing's lower rail.
  const double floor =
      footprintFloor(evidence, x, y, footprint, ground, voxel, robot.max_step).value_or(ground);
  return under.inBand(floor + bodyBottom(robot, evidence), floor + bodyTop(robot));
}

double evidenceFloor(const TerrainEvidence& evidence, double x, double y, const RobotConfig& robot,
                     double ground, double voxel) {
  return footprintFloor(evidence, x, y, robot.footprintRadius(), ground, voxel, robot.max_step)
      .value_or(ground);
}

bool columnSeenThrough(const TerrainEvidence& evidence, const Vec2& lo, const Vec2& hi, double x,
                       double y, double radius, double top) {
  // The square's cells: its faces lie on cell faces (the voxel edge is a multiple of the cell's
  // in every shipped config), so the cells are those of its inner points.
  const double in = 1e-6 * evidence.resolution();
  return evidence.forEachCellOverlapping(
      evidence.index(lo.x() + in), evidence.index(hi.x() - in), evidence.index(lo.y() + in),
      evidence.index(hi.y() - in), Vec2(x, y), radius,
      [&](std::int64_t ix, std::int64_t iy) { return evidence.at(ix, iy).pass_min < top; });
}

bool evidenceBodyMayHitAlong(const TerrainEvidence& evidence, const Vec2& a, const Vec2& b,
                             const RobotConfig& robot, double ground_min, double ground_max,
                             double voxel) {
  if (evidence.empty()) return false;
  const TerrainEvidence::DiscReturns along =
      evidence.returnsAlong(a, b, robot.footprintRadius(),
                            bandBottom(ground_min, voxel, robot.max_step), ground_max + kFace);
  return mayHit(along, robot, evidence, ground_min, ground_max);
}

}  // namespace gg::map::detail
