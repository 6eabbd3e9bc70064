#include "gg/gain/known_columns.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace gg::gain {

void readKnownColumns(const map::OccupancyMap& map, double z, const Aabb& window,
                      KnownColumns* out) {
  // Map frame keys: index + 2^15 (OctoMap's tree_max_val at depth 16).
  constexpr std::int64_t kKeyOffset = 32768;
  const double res = map.resolution();
  out->resolution = res;
  out->i0 = static_cast<std::int64_t>(std::floor(window.min.x() / res));
  out->j0 = static_cast<std::int64_t>(std::floor(window.min.y() / res));
  out->width = static_cast<std::int64_t>(std::floor(window.max.x() / res)) - out->i0 + 1;
  out->height = static_cast<std::int64_t>(std::floor(window.max.y() / res)) - out->j0 + 1;
  out->known.assign(static_cast<std::size_t>(out->width * out->height), 0);
  // The leaves of the window's box at the robot's height, each written over the columns it
  // covers: a pruned free leaf of 2^l keys costs one visit, not 4^l lookups. Columns no leaf
  // covers stay unknown.
  const auto key = [](std::int64_t i) { return static_cast<octomap::key_type>(i + kKeyOffset); };
  const std::int64_t kz = static_cast<std::int64_t>(std::floor(z / res));
  const octomap::OcTree& tree = *map.octree();
  const octomap::OcTreeKey lo(key(out->i0), key(out->j0), key(kz));
  const octomap::OcTreeKey hi(key(out->i0 + out->width - 1), key(out->j0 + out->height - 1),
                              key(kz));
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    const std::int64_t n = std::int64_t{1} << (depth - it.getDepth());
    const octomap::OcTreeKey k = it.getIndexKey();
    const std::uint8_t value = tree.isNodeOccupied(*it) ? 2 : 1;
    const std::int64_t x0 = std::max<std::int64_t>(k[0] - kKeyOffset, out->i0) - out->i0;
    const std::int64_t x1 =
        std::min<std::int64_t>(k[0] - kKeyOffset + n, out->i0 + out->width) - out->i0;
    const std::int64_t y0 = std::max<std::int64_t>(k[1] - kKeyOffset, out->j0) - out->j0;
    const std::int64_t y1 =
        std::min<std::int64_t>(k[1] - kKeyOffset + n, out->j0 + out->height) - out->j0;
    for (std::int64_t y = y0; y < y1; ++y) {
      std::uint8_t* row = &out->known[static_cast<std::size_t>(y * out->width)];
      std::fill(row + x0, row + x1, value);
    }
  }
}

}  // namespace gg::gain
