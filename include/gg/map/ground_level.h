#ifndef GG_MAP_GROUND_LEVEL_H_
#define GG_MAP_GROUND_LEVEL_H_

#include <cmath>

namespace gg::map {

/// Tolerance (in cells) within which a height counts as lying on a cell face; it absorbs the
/// rounding of heights such as 0.1 + 0.2 that are meant to be a multiple of the resolution.
constexpr double kCellFaceTolerance = 1e-6;

/// The quantised ground of a voxel map: a floor surface at height `surface_z` (the top of the
/// solid below the robot) lies in the voxel just below it, and a voxel map knows only that the
/// voxel is occupied, so the ground the robot stands on is that voxel's top face:
/// ceil((z - frame_z) / res) * res + frame_z, where a height within kCellFaceTolerance cells of
/// a face is that face. The function is idempotent (a quantised ground maps to itself), so it can
/// be applied to a true height, a ground-truth grid height or a planner state alike.
///
/// This is graphgain's one definition of "ground height": the state classifier reads it as the
/// top of the highest occupied voxel of a column, insertRobotFootprint marks the voxel below it as
/// floor and the voxels above it as free, the simulated robot's sensor sits sensor_height above
/// it, and the ground truth's start ground is converted with it. The quantised ground is at most
/// one voxel above the true floor.
inline double groundLevel(double surface_z, double resolution, double frame_z = 0.0) {
  const double cells = (surface_z - frame_z) / resolution;
  return std::ceil(cells - kCellFaceTolerance) * resolution + frame_z;
}

}  // namespace gg::map

#endif  // GG_MAP_GROUND_LEVEL_H_
