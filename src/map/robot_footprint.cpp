#include "gg/map/robot_footprint.h"

#include <algorithm>
#include <vector>

#include "footprint_cells.h"

namespace gg::map {

Vec3 standingSensorPosition(const OccupancyMap& map, const RobotConfig& robot, double x, double y,
                            double surface_z) {
  return Vec3(x, y, map.groundLevel(surface_z) + robot.sensor_height);
}

RobotConfig voxelCore(const RobotConfig& robot, const MapConfig& map) {
  if (!map.exact_footprint) return robot;
  RobotConfig core = robot;
  core.radius = std::max(robot.radius - 0.5 * map.resolution, 0.01 * robot.radius);
  core.length = std::max(robot.length - map.resolution, 0.01 * robot.length);
  core.width = std::max(robot.width - map.resolution, 0.01 * robot.width);
  return core;
}

void insertRobotFootprint(OccupancyMap& map, const RobotConfig& robot, const Vec3& sensor_position,
                          bool update_inner) {
  const octomap::OcTree& tree = *map.octree();
  const double res = map.resolution();
  // The quantised ground (idempotent, so a sensor placed by standingSensorPosition or a planner
  // state gives the same cells), in the map frame like every key computation below.
  const double ground = map.groundLevel(sensor_position.z() - robot.sensor_height);
  const Vec3 local = map.toLocal(Vec3(sensor_position.x(), sensor_position.y(), ground));
  const double sensor_z = local.z() + robot.sensor_height;
  // The floor voxel is the one whose top face is the ground; the body voxels run from the one
  // above it to the top of the classifier's slab around the sensor (the same key arithmetic).
  const octomap::key_type kz_floor = tree.coordToKey(local.z() - 0.5 * res);
  const octomap::key_type kz_top = tree.coordToKey(sensor_z + robot.observed_half_height);
  std::vector<Vec3> floor, body;
  detail::forEachFootprintColumn(
      tree, local.x(), local.y(), voxelCore(robot, map.config()).footprintRadius(),
      [&](octomap::key_type kx, octomap::key_type ky) {
        const double cx = tree.keyToCoord(kx), cy = tree.keyToCoord(ky);
        floor.push_back(map.toWorld(Vec3(cx, cy, tree.keyToCoord(kz_floor))));
        for (int kz = kz_floor + 1; kz <= static_cast<int>(kz_top); ++kz) {
          body.push_back(
              map.toWorld(Vec3(cx, cy, tree.keyToCoord(static_cast<octomap::key_type>(kz)))));
        }
      });
  map.setCells(body, CellState::kFree, /*update_inner=*/false);
  map.setCells(floor, CellState::kOccupied, update_inner);
  // The exact footprint's rim asks the evidence whether rays passed over a cell; the robot's own
  // body has (its inscribed disc for a box, whose corners turn with the heading).
  if (map.config().exact_footprint) {
    const double r = robot.shape == RobotConfig::Shape::kCylinder
                         ? robot.radius
                         : 0.5 * std::min(robot.length, robot.width);
    map.insertFootprintPass(sensor_position.head<2>(), r, ground, robot.ground_clearance,
                            ground + robot.sensor_height);
  }
}

}  // namespace gg::map
