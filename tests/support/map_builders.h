#ifndef GG_TESTS_SUPPORT_MAP_BUILDERS_H_
#define GG_TESTS_SUPPORT_MAP_BUILDERS_H_

#include <vector>

#include "gg/common/cell_state.h"
#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"

namespace gg::test {

/// Sets every map cell whose centre lies in [min, max) to `state`.
inline void fillBox(map::OccupancyMap& map, const Vec3& min, const Vec3& max, CellState state) {
  const double res = map.resolution();
  std::vector<Vec3> pts;
  for (double x = min.x() + 0.5 * res; x < max.x(); x += res) {
    for (double y = min.y() + 0.5 * res; y < max.y(); y += res) {
      for (double z = min.z() + 0.5 * res; z < max.z(); z += res) pts.emplace_back(x, y, z);
    }
  }
  map.setCells(pts, state);
}

/// A fully observed room: floor top at z = 0, free space up to `height`, over [min, max] in xy.
inline void makeObservedFloor(map::OccupancyMap& map, const Vec2& min, const Vec2& max,
                              double height = 2.4) {
  const double res = map.resolution();
  fillBox(map, Vec3(min.x(), min.y(), -res), Vec3(max.x(), max.y(), 0.0), CellState::kOccupied);
  fillBox(map, Vec3(min.x(), min.y(), 0.0), Vec3(max.x(), max.y(), height), CellState::kFree);
}

}  // namespace gg::test

#endif  // GG_TESTS_SUPPORT_MAP_BUILDERS_H_
