#ifndef GG_TESTS_MAP_APPROACH_H_
#define GG_TESTS_MAP_APPROACH_H_

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gg/config/world_loader.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/robot_footprint.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/ground_truth.h"

namespace gg::map {

/// The robot drives on a floor at 0.17 m, scanning every 0.1 m, in one of the unit worlds
/// (configs/worlds/unit) whose floor lies there: the terrain evidence and exact footprint tests.
struct Approach {
  explicit Approach(const std::string& world)
      : truth(config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/unit/" + world)) {}
  world::GroundTruth truth;
  RobotConfig robot = [] {
    RobotConfig r;
    r.unobserved_floor = RobotConfig::UnobservedFloor::kAssumeLevel;
    return r;
  }();

  /// Scans every 0.1 m from (1.0, y) to (x_end, y).
  OccupancyMap drive(double terrain_resolution, double y = 0.3, double x_end = 4.0) const {
    return driveAlong(terrain_resolution, {Vec2(1.0, y), Vec2(x_end, y)});
  }
  /// Scans every 0.1 m along the polyline `path` into a map that keeps occupied voxels, with
  /// terrain evidence at `terrain_resolution` (0: none).
  OccupancyMap driveAlong(double terrain_resolution, const std::vector<Vec2>& path) const {
    MapConfig config;
    config.keep_occupied = true;
    config.terrain_resolution = terrain_resolution;
    return driveWith(config, path);
  }
  /// Scans every 0.1 m along the polyline `path` into a map with `config`.
  OccupancyMap driveWith(const MapConfig& config, const std::vector<Vec2>& path) const {
    OccupancyMap map(config);
    const sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    sensor::Scan scan;
    for (std::size_t leg = 0; leg + 1 < path.size(); ++leg) {
      const Vec2 d = path[leg + 1] - path[leg];
      const int steps = static_cast<int>(std::round(d.norm() / 0.1));
      for (int i = leg == 0 ? 0 : 1; i <= steps; ++i) {
        const Vec2 p = path[leg] + d * (static_cast<double>(i) / steps);
        const Vec3 sensor = standingSensorPosition(map, robot, p.x(), p.y(), 0.17);
        lidar.scan(sensor, 0.0, scan);
        map.insertScan(scan.points, scan.origin);
        insertRobotFootprint(map, robot, sensor);
      }
    }
    return map;
  }
};

}  // namespace gg::map

#endif  // GG_TESTS_MAP_APPROACH_H_
