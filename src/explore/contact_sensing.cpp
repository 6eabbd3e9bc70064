#include "gg/explore/contact_sensing.h"

#include <algorithm>
#include <cmath>

namespace gg::explore {

Contact senseContact(const world::DenseGrid& g, const map::RobotConfig& robot, double ground_z,
                     double map_resolution, const Vec2& at) {
  Contact out;
  const double r = robot.footprintRadius();
  const double res = g.resolution();
  const double z_lo = ground_z - robot.max_step - map_resolution;
  const double z_hi = ground_z + robot.ground_clearance + robot.body_height;
  // Every cell of the disc's bounding box grown by a cell, by index (samples at a cell's edge
  // could fall into its neighbour), so that a cell the disc overlaps only at its corner is
  // among them.
  const world::Index3 lo = g.globalIndex(Vec3(at.x() - r - res, at.y() - r - res, z_lo));
  const world::Index3 hi = g.globalIndex(Vec3(at.x() + r + res, at.y() + r + res, z_hi));
  for (int k = lo.z(); k <= hi.z(); ++k) {
    for (int j = lo.y(); j <= hi.y(); ++j) {
      for (int i = lo.x(); i <= hi.x(); ++i) {
        const world::Index3 l = world::Index3(i, j, k) - g.origin();
        if ((l.array() < 0).any() || (l.array() >= g.dims().array()).any()) continue;
        const Vec3 c = g.cellCenter(l);
        if (c.z() < z_lo || c.z() >= z_hi) continue;
        const CellState s = g.at(l);
        if (s == CellState::kOccupied && c.z() > ground_z + robot.ground_clearance) {
          // The obstacles the body meets by world::BodyCheck's rule: every cell whose square
          // the footprint disc overlaps. A test of the cell's centre within r + res/2 missed a
          // bush cell the disc overlapped at its corner, so the map never learnt it (outdoor
          // world, seed 5).
          const double ex = std::max(std::abs(c.x() - at.x()) - 0.5 * res, 0.0);
          const double ey = std::max(std::abs(c.y() - at.y()) - 0.5 * res, 0.0);
          if (ex * ex + ey * ey < r * r - 1e-9) out.occupied.push_back(c);
        } else if (s == CellState::kFree && c.z() < ground_z &&
                   (c.head<2>() - at).norm() <= r + 0.5 * res) {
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
