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
/// since it last looked: the tiles of the voxels whose state a write changed (or a superset).
/// Not thread safe.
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

  /// The latest stamp of the tiles holding keys in [x_lo, x_hi] x [y_lo, y_hi] (0: none).
  std::uint64_t latest(unsigned x_lo, unsigned x_hi, unsigned y_lo, unsigned y_hi) const {
    std::uint64_t out = 0;
    for (unsigned tx = x_lo >> kShift; tx <= (x_hi >> kShift); ++tx) {
      for (unsigned ty = y_lo >> kShift; ty <= (y_hi >> kShift); ++ty) {
        const auto it = stamps_.find(OccupancyMap::packTile(tx, ty));
        if (it != stamps_.end()) out = std::max(out, it->second);
      }
    }
    return out;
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
