#ifndef GG_MAP_CELL_MEMO_H_
#define GG_MAP_CELL_MEMO_H_

#include <array>
#include <cstddef>
#include <cstdint>

#include <octomap/OcTreeKey.h>

#include "gg/common/cell_state.h"

namespace gg::map::detail {

/// A small open-addressing memo of voxel states for one motion check. The samples of a motion
/// lie half a voxel apart, so their footprints share most columns; remembering what the octree
/// said saves most of its descents. Generations make reset() O(1); when the table is three
/// quarters full, further lookups bypass it. Not thread safe: one per thread (thread_local).
class CellMemo {
 public:
  /// Forgets everything (the next motion, or another map).
  void reset() {
    used_ = 0;
    if (++generation_ == 0) {
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }

  /// The state of `key`, from the memo or from lookup() (then remembered).
  template <typename Lookup>
  CellState get(const octomap::OcTreeKey& key, Lookup&& lookup) {
    const std::uint64_t packed =
        (std::uint64_t{key[0]} << 32) | (std::uint64_t{key[1]} << 16) | std::uint64_t{key[2]};
    std::size_t h = static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> (64 - kBits));
    for (;;) {
      Slot& s = slots_[h];
      if (s.generation != generation_) {
        if (4 * used_ >= 3 * kSize) return lookup();
        ++used_;
        s.generation = generation_;
        s.key = packed;
        s.state = lookup();
        return s.state;
      }
      if (s.key == packed) return s.state;
      h = (h + 1) & (kSize - 1);
    }
  }

 private:
  static constexpr int kBits = 11;
  static constexpr std::size_t kSize = std::size_t{1} << kBits;
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;
    CellState state = CellState::kUnknown;
  };
  std::array<Slot, kSize> slots_{};
  std::uint32_t generation_ = 1;
  std::size_t used_ = 0;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_CELL_MEMO_H_
