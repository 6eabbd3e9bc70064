#include "gg/map/robot_footprint.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace gg::map {

void insertRobotFootprint(OccupancyMap& map, const RobotConfig& robot,
                          const Vec3& sensor_position) {
  const double res = map.resolution();
  const double r = robot.footprintRadius();
  const double ground = sensor_position.z() - robot.sensor_height;
  const double top = sensor_position.z() + robot.observed_half_height;
  std::vector<Vec3> floor, body;
  const auto first = [&](double v) { return (std::floor(v / res) + 0.5) * res; };
  for (double x = first(sensor_position.x() - r); x < sensor_position.x() + r + 0.5 * res;
       x += res) {
    for (double y = first(sensor_position.y() - r); y < sensor_position.y() + r + 0.5 * res;
         y += res) {
      // The same cells the classifier examines: those whose square meets the footprint disc.
      const double dx = std::max(0.0, std::abs(x - sensor_position.x()) - 0.5 * res);
      const double dy = std::max(0.0, std::abs(y - sensor_position.y()) - 0.5 * res);
      if (dx * dx + dy * dy > r * r) continue;
      // The floor cell is the one just below the ground surface.
      floor.emplace_back(x, y, ground - 0.5 * res);
      // Every cell that overlaps [ground, top], so the classifier's slab is covered.
      for (double z = first(ground + 0.5 * res); z < top + 0.5 * res; z += res) {
        body.emplace_back(x, y, z);
      }
    }
  }
  map.setCells(body, CellState::kFree);
  map.setCells(floor, CellState::kOccupied);
}

}  // namespace gg::map
