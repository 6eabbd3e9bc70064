#ifndef GG_MAP_ROBOT_FOOTPRINT_H_
#define GG_MAP_ROBOT_FOOTPRINT_H_

#include "gg/common/types.h"
#include "gg/map/map_config.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_config.h"

namespace gg::map {

/// The sensor position of a robot standing at (x, y) on a floor surface at world height
/// `surface_z`: the map's quantised ground (OccupancyMap::groundLevel) plus the sensor height. The
/// simulated robot mounts its LiDAR there and the planner's start state is this point, so robot
/// pose, sensor origin and classifier agree on one ground (at most one voxel above the floor).
Vec3 standingSensorPosition(const OccupancyMap& map, const RobotConfig& robot, double x, double y,
                            double surface_z);

/// The robot that the voxel rules of StateClassifier and insertRobotFootprint check: `robot`
/// itself, or with MapConfig::exact_footprint its core, whose footprint is at least half a voxel
/// smaller on every side (cylinder: radius less half a voxel; box: length and width less a
/// voxel), kept at a hundredth of the original or more. The terrain evidence checks the rest.
RobotConfig voxelCore(const RobotConfig& robot, const MapConfig& map);

/// Writes what a robot standing with its sensor at `sensor_position` knows without its LiDAR:
/// the floor voxels under its footprint are occupied (its wheels stand on them) and the voxels from
/// the ground up to the top of the observed slab are free (its body is there). The ground is the
/// quantised ground of the sensor position's height minus sensor_height (so a true-floor height
/// and a quantised one give the same cells); the cells touched are exactly those the classifier
/// examines for this pose (squares meeting the footprint disc, the same key arithmetic), so the
/// robot's own state classifies as free on flat ground at any floor height. With
/// MapConfig::exact_footprint those are the columns of the footprint's core (voxelCore): a robot
/// standing in a 0.9 m door does not clear the jambs' voxels beside its core; its whole body
/// is recorded in the terrain evidence instead (OccupancyMap::insertFootprintPass), which the
/// rim rule of the exact footprint reads. The exploration loop
/// calls this at every pose, as a ground robot's odometry and terrain contact provide this
/// knowledge.
/// `update_inner` as for OccupancyMap::insertScan (the loop defers it to its next plan).
void insertRobotFootprint(OccupancyMap& map, const RobotConfig& robot, const Vec3& sensor_position,
                          bool update_inner = true);

}  // namespace gg::map

#endif  // GG_MAP_ROBOT_FOOTPRINT_H_
