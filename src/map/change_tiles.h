#ifndef GG_MAP_CHANGE_TILES_H_
#define GG_MAP_CHANGE_TILES_H_

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "gg/map/occupancy_map.h"

namespace gg::map::detail {

/// The map revision at which each x/y tile of OctoMap keys (OccupancyMap::kTileShift) was last
/// written, so that a consumer of the map (the coverage meter) can revisit only what changed
/// since it last looked. A scan stamps every tile of its rays' bounding box, which is a superset
/// of the tiles its rays touch; a set of cells stamps the tiles of its keys. Not thread safe.
class ChangeTiles {
 public:
  static constexpr unsigned kShift = OccupancyMap::kTileShift;

  /// Stamps every tile that holds a key in [x_lo, x_hi] x [y_lo, y_hi] with `revision`.
  void mark(unsigned x_lo, unsigned x_hi, unsigned y_lo, unsigned y_hi, std::uint64_t revision) {
    for (unsigned tx = x_lo >> kShift; tx <= (x_hi >> kShift); ++tx) {
      for (unsigned ty = y_lo >> kShift; ty <= (y_hi >> kShift); ++ty) {
        stamps_[OccupancyMap::packTile(tx, ty)] = revision;
      }
    }
  }

  /// The packed tiles stamped after `since`, in ascending order.
  void since(std::uint64_t since, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (const auto& [tile, stamp] : stamps_) {
      if (stamp > since) out.push_back(tile);
    }
    std::sort(out.begin(), out.end());
  }

 private:
  std::unordered_map<std::uint32_t, std::uint64_t> stamps_;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_CHANGE_TILES_H_
