#ifndef GG_MAP_ROBOT_FOOTPRINT_H_
#define GG_MAP_ROBOT_FOOTPRINT_H_

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_config.h"

namespace gg::map {

/// Writes what a robot standing with its sensor at `sensor_position` knows without its LiDAR:
/// the floor cells under its footprint are occupied (its wheels stand on them) and the cells from
/// the ground up to the top of the observed slab are free (its body is there). The cells touched
/// are those the classifier examines for this pose (squares meeting the footprint disc), so the
/// robot's own state classifies as free on flat ground. The exploration loop calls this at every
/// pose, as a ground robot's odometry and terrain contact provide this knowledge.
void insertRobotFootprint(OccupancyMap& map, const RobotConfig& robot,
                          const Vec3& sensor_position);

}  // namespace gg::map

#endif  // GG_MAP_ROBOT_FOOTPRINT_H_
