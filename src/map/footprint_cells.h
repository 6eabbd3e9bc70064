#ifndef GG_MAP_FOOTPRINT_CELLS_H_
#define GG_MAP_FOOTPRINT_CELLS_H_

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

namespace gg::map::detail {

/// Calls fn(kx, ky) for every map column whose square meets the footprint disc of radius r
/// centred at (x, y), map frame. The classifier and insertRobotFootprint both use it, so the
/// footprint knowledge written for a pose covers exactly the cells classified for that pose.
template <typename Fn>
void forEachFootprintColumn(const octomap::OcTree& tree, double x, double y, double r, Fn&& fn) {
  const double half = 0.5 * tree.getResolution();
  const octomap::key_type kx0 = tree.coordToKey(x - r), kx1 = tree.coordToKey(x + r);
  const octomap::key_type ky0 = tree.coordToKey(y - r), ky1 = tree.coordToKey(y + r);
  for (octomap::key_type kx = kx0; kx <= kx1; ++kx) {
    const double dx = std::max(0.0, std::abs(x - tree.keyToCoord(kx)) - half);
    for (octomap::key_type ky = ky0; ky <= ky1; ++ky) {
      const double dy = std::max(0.0, std::abs(y - tree.keyToCoord(ky)) - half);
      if (dx * dx + dy * dy > r * r) continue;
      fn(kx, ky);
    }
  }
}

}  // namespace gg::map::detail

#endif  // GG_MAP_FOOTPRINT_CELLS_H_
