#ifndef GG_MAP_CELL_MEMO_H_
#define GG_MAP_CELL_MEMO_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

#include "gg/common/cell_state.h"

namespace gg::map::detail {

/// An open-addressing memo of voxel states, valid while the map does not change: one motion
/// check (the samples of a motion lie half a voxel apart, so their footprints share most
/// columns), or a whole planning solve (StateClassifier::MemoScope: the motions of a graph
/// share their nodes' footprints). Remembering what the octree said saves most of its descents.
/// Generations make reset() O(1). When the table is three quarters full, further lookups
/// bypass it, or (reset_when_full) it starts over. Not thread safe: one per thread.
class CellMemo {
 public:
  /// A table of 2^bits slots.
  CellMemo(int bits, bool reset_when_full)
      : bits_(bits),
        size_(std::size_t{1} << bits),
        reset_when_full_(reset_when_full),
        slots_(size_) {}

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
    std::size_t h = static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
    for (;;) {
      Slot& s = slots_[h];
      if (s.generation != generation_) {
        if (4 * used_ >= 3 * size_) {
          if (!reset_when_full_) return lookup();
          reset();
          return get(key, lookup);
        }
        ++used_;
        s.generation = generation_;
        s.key = packed;
        s.state = lookup();
        return s.state;
      }
      if (s.key == packed) return s.state;
      h = (h + 1) & (size_ - 1);
    }
  }

 private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t generation = 0;
    CellState state = CellState::kUnknown;
  };
  int bits_;
  std::size_t size_;
  bool reset_when_full_;
  std::vector<Slot> slots_;
  std::uint32_t generation_ = 1;
  std::size_t used_ = 0;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_CELL_MEMO_H_
