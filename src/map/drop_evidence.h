#ifndef GG_MAP_DROP_EVIDENCE_H_
#define GG_MAP_DROP_EVIDENCE_H_

#include <functional>

#include "gg/map/robot_config.h"
#include "gg/map/state_classifier.h"
#include "gg/map/terrain_evidence.h"

namespace gg::map::detail {

/// How far below the floor a ray must pass over a cell to count as evidence that the cell has no
/// floor there (m), and the height tolerance of the exact spread rule. The simulated LiDAR has no
/// range noise; this absorbs the float rounding of the rays.
constexpr double kDropEvidenceDepth = 0.01;

/// The shadow of a step down. A step's edge hides the floor just beyond it from a sensor on the
/// upper side: the rays that graze the edge land farther on, so the cells between hold passes
/// below the upper floor and no return of their own, which is what a drop's rim shows too. The
/// floor beyond the shadow tells them apart: a step's lower side holds returns within a step
/// below the floor and no higher than the passes; a pit's floor lies deeper. (A gap no wider than
/// the reach below whose far side lies within a step below the floor reads as a step's shadow:
/// the garage's 0.2 m slot between its top deck and the ramp beside it. A floor between a ramp's
/// treads, the footprint's lower quartile on a riser's face, leaves no margin to tell it by how
/// far the far side lies below.)
///
/// The tangent of the steepest descent of a ray: the LiDAR's lowest beam, 15 degrees down (the
/// VLP-16's, LidarConfig's default). A ray that reaches the floor farther away descends less
/// steeply and casts a longer shadow, so a step seen from anywhere keeps at least the shadow
/// this ray casts.
constexpr double kSteepestRayTan = 0.2679;
/// The farthest (m) from a shadowed cell that the lower side's returns may lie: the shortest
/// shadow a step of `max_step` casts, along the steepest ray (0.75 m for 0.2 m). The garage's
/// ramps (0.1 m treads) seen from up the ramp made every tread's foot a drop; the robot, which saw
/// the ramp from below on its way up, could not come back down once its rays from above had
/// replaced that evidence (3 runs of 5), and from below a tread was a drop wherever the
/// footprint's floor was the upper tread's.
inline double stepShadowReach(double max_step) { return max_step / kSteepestRayTan; }

/// Whether the robot's map holds an occupied voxel between the heights `z_lo` and `z_hi` (both
/// excluded, with the voxels holding them) in its column at (x, y) (map frame): a deck's slab
/// between a ray that passed over the floor below and the deck's floor.
using SolidBetween = std::function<bool(double x, double y, double z_lo, double z_hi)>;

/// What the terrain evidence says of a footprint the voxels accept.
struct EvidenceVerdict {
  StateReason reason = StateReason::kNone;  ///< kNone, kDrop or kRoughTerrain.
  double spread = 0.0;                      ///< kRoughTerrain: the exact height spread (m).
};

/// The terrain evidence's verdict on the robot standing at (x, y) (map frame) on the map's
/// quantised ground `ground` (voxel edge `voxel`), with the rules the voxels cannot apply:
///
/// - **Drop**: a cell whose centre lies within the footprint radius plus `clearance` was passed
///   over by a ray more than kDropEvidenceDepth below the footprint's floor and holds no return
///   within a step below that floor, nor (with `step_shadows`, MapConfig::step_shadows) has a cell
///   within stepShadowReach a return within a step below the floor and no higher than the pass
///   (the shadow of a step down). The floor is the lower quartile of the lowest returns of the
///   cells within the footprint radius that lie within the voxel search's reach below `ground`
///   (the exact heights the quantised ground stands for); with fewer than three there is no drop
///   verdict. Not the highest, because the quantised ground is the highest voxel top under the
///   footprint, which may be a platform's edge the footprint only touches, and the cells at an
///   obstacle's foot hold returns on its side; not the lowest, because a rim's cells may hold
///   returns on the pit's wall below it. The evidence keeps one lowest pass per cell, so on a deck
///   above an observed floor every cell was passed over far below; a pass that `solid_between`
///   (when set) says a solid voxel separates from the floor is the floor below's, not a drop.
/// - **Rough terrain** (only when `uneven`: the voxels show columns of different heights or a
///   step from the reference): the grounds of the cells within the footprint radius whose lowest
///   returns lie within the voxel search's reach below `ground` spread beyond the step or slope
///   limit (RobotConfig::terrainTooRough with kDropEvidenceDepth as the tolerance). A cell's
///   ground is its lowest return, or the top of a riser it holds (riserTop in the .cpp).
EvidenceVerdict evidenceVerdict(const TerrainEvidence& evidence, double x, double y,
                                const RobotConfig& robot, double clearance, double ground,
                                double voxel, bool uneven, const SolidBetween& solid_between = {},
                                bool step_shadows = false);

/// The terrain evidence's body check of the robot standing at (x, y) (map frame) on the map's
/// quantised ground `ground`: true when a cell whose square the footprint disc overlaps holds a
/// return in a bin lying wholly within the body's heights, from max(ground_clearance, max_step)
/// plus half a cell above the floor to the body's top, the floor being the footprint's exact
/// floor of evidenceVerdict (or `ground` where the returns do not show it). It catches what the
/// voxels lose: a door jamb covering a tenth of a 0.3 m voxel that the rays through the door made
/// free (default world, seed 1: the only collision of the acceptance campaign at 4b8e071), and
/// a rail the quantised ground lifts the body above.
bool evidenceBodyHit(const TerrainEvidence& evidence, double x, double y, const RobotConfig& robot,
                     double ground, double voxel);

/// The footprint's exact floor of evidenceVerdict for the robot standing at (x, y) (map frame) on
/// the quantised ground `ground`, or `ground` where the returns do not show it.
double evidenceFloor(const TerrainEvidence& evidence, double x, double y, const RobotConfig& robot,
                     double ground, double voxel);

/// The exact footprint's rim rule for one occupied map column (its square [lo, hi], map frame):
/// true when every cell of the evidence inside the square that the footprint disc of `radius`
/// around (x, y) overlaps (touching is no overlap) was passed over by a ray below `top` (the
/// body's top), which no wall or box standing there allows. A cell without evidence was not.
/// Where it is false, the voxel's obstacle may lie in the footprint: a door jamb's corner that no
/// ray reached (the LiDAR sees nothing within 0.56 m below 0.6 m) holds no return to show it.
bool columnSeenThrough(const TerrainEvidence& evidence, const Vec2& lo, const Vec2& hi, double x,
                       double y, double radius, double top);

/// False when evidenceBodyHit is false for every position on the segment [a, b] (map frame)
/// whose quantised ground lies in [ground_min, ground_max]: one pass over the cells along a
/// motion instead of one per sample (true means some sample may hit; check each).
bool evidenceBodyMayHitAlong(const TerrainEvidence& evidence, const Vec2& a, const Vec2& b,
                             const RobotConfig& robot, double ground_min, double ground_max,
                             double voxel);

}  // namespace gg::map::detail

#endif  // GG_MAP_DROP_EVIDENCE_H_
