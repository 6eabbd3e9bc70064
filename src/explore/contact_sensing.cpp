#include "gg/explore/contact_sensing.h"

namespace gg::explore {

Contact senseContact(const world::DenseGrid& g, const map::RobotConfig& robot, double ground_z,
                     double map_resolution, const Vec2& at) {
  Contact out;
  const double r = robot.footprintRadius();
  const double res = g.resolution();
  const double z_lo = ground_z - robot.max_step - map_resolution;
  const double z_hi = ground_z + robot.ground_clearance + robot.body_height;
  for (double z = z_lo + 0.5 * res; z < z_hi; z += res) {
    for (double y = at.y() - r; y <= at.y() + r; y += res) {
      for (double x = at.x() - r; x <= at.x() + r; x += res) {
        const auto l = g.localIndex(Vec3(x, y, z));
        if (!l) continue;
        const Vec3 c = g.cellCenter(*l);
        if ((c.head<2>() - at).norm() > r + 0.5 * res) continue;
        const CellState s = g.at(*l);
        if (s == CellState::kOccupied && c.z() > ground_z + robot.ground_clearance) {
          out.occupied.push_back(c);
        } else if (s == CellState::kFree && c.z() < ground_z) {
          out.free.push_back(c);
        }
      }
    }
  }
  return out;
}

std::optional<Vec3> repeatedRefusalBlock(const std::vector<Vec2>& earlier, const Vec2& from,
                                         const Vec2& at, double ground_z,
                                         const map::RobotConfig& robot, double map_resolution) {
  bool repeated = false;
  for (const Vec2& p : earlier) repeated = repeated || (p - at).norm() < map_resolution;
  if (!repeated) return std::nullopt;
  return blockAhead(from, at, ground_z, robot, map_resolution);
}

std::optional<Vec3> blockAhead(const Vec2& from, const Vec2& at, double ground_z,
                               const map::RobotConfig& robot, double map_resolution) {
  if (!((at - from).norm() > 1e-9)) return std::nullopt;
  const Vec2 dir = (at - from).normalized();
  const Vec2 block = from + (robot.footprintRadius() + 1.5 * map_resolution) * dir;
  return Vec3(block.x(), block.y(), ground_z + robot.ground_clearance + 0.5 * robot.body_height);
}

}  // namespace gg::explore
