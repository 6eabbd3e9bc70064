#ifndef GG_EXPLORE_FLOOR_EDGES_H_
#define GG_EXPLORE_FLOOR_EDGES_H_

#include <functional>

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"

namespace gg::explore {

/// The robot's heights that a floor edge is measured in (map::RobotConfig's, in metres).
struct FloorEdgeShape {
  double sensor_height = 0.75;  ///< Sensor above the ground.
  double max_step = 0.2;        ///< Largest height change the robot drives over.
  double body_top = 0.6;        ///< Top of the body above the ground (clearance + body height).
};

/// Floor edges: the global stage's frontiers on floors other than the robot's (issue 23).
///
/// **Why.** The global frontiers (Frontiers) are unknown voxels at the robot's sensor height, so
/// they find what the robot's own floor leads to and nothing on another level. A ramp's surface
/// above the sensor is seen from the floor below only along the few rings that the rising beams
/// draw on it (a VLP-16's beams are 2 degrees apart): the voxels over the rest are free (the rays
/// passed over it), its own voxels unknown. No voxel at any sensor height is a frontier there,
/// and the gains count nothing on it, so a robot that has explored its floor ends the run at
/// the ramp's foot (garage, both gains: the ground floor only).
///
/// A floor edge is where the observed floor ends and unobserved floor with room for the body
/// begins: a map column whose voxel v is occupied with the voxel above it free (its top face is
/// the quantised ground, as ground_level.h defines it) and no occupied voxel in the body's
/// heights above it, beside a column (x/y neighbour) that in the ground search's band around
/// that ground (the step limit plus half a voxel) holds no occupied voxel and at least one
/// unknown one (its floor is not observed, nor observed missing: a drop is free all the way
/// down), and no occupied voxel in the body's heights above the band. Its position is the
/// sensor's over the observed ground, so it is a target the robot can stand at. It says nothing
/// about whether the level is reachable: the global stage tries, and gives it up as any
/// frontier.
///
/// @return whether the column of the sensor position `sensor` (ground = z - sensor_height) is a
///         floor edge in `map`.
bool isFloorEdge(const map::OccupancyMap& map, const Vec3& sensor, const FloorEdgeShape& shape);

/// Calls `found(sensor_position)` for every floor edge of `map` in the x/y box [lo, hi] with
/// its ground in [z_lo, z_hi] (world frame), skipping grounds within the step limit plus half a
/// voxel of `skip_ground` (the robot's own floor, where the sensor-height frontiers look),
/// column by column in x then y, each column top down.
void findFloorEdges(const map::OccupancyMap& map, const Vec2& lo, const Vec2& hi, double z_lo,
                    double z_hi, double skip_ground, const FloorEdgeShape& shape,
                    const std::function<void(const Vec3&)>& found);

/// The box of `map`'s known voxels (world frame, their faces included): where findFloorEdges
/// looks with LoopConfig::floor_frontiers_whole_map. An empty map gives an empty box at the
/// frame's origin.
Aabb knownBox(const map::OccupancyMap& map);

}  // namespace gg::explore

#endif  // GG_EXPLORE_FLOOR_EDGES_H_
