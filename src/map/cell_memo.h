#ifndef GG_MAP_CELL_MEMO_H_
#define GG_MAP_CELL_MEMO_H_

#include <algorithm>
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
///
/// With `dense`, keys within a box around the first key after a reset (128 x 128 columns, 64
/// voxels high: a 38 m square at 0.3 m, more than a planning window) are remembered in a plain
/// array instead, one byte per voxel, indexed without hashing; the table holds the rest. A
/// solve asks for hundreds of thousands of voxels, where the hash probe was the classifier's
/// largest cost. The array (1 MiB) is cleared when it is first used after a reset.
class CellMemo {
 public:
  /// A table of 2^bits slots, and the dense box when `dense`.
  CellMemo(int bits, bool reset_when_full, bool dense = false)
      : bits_(bits),
        size_(std::size_t{1} << bits),
        reset_when_full_(reset_when_full),
        slots_(size_),
        dense_(dense ? kDenseX * kDenseY * kDenseZ : 0) {}

  /// Forgets everything (the next motion, or another map).
  void reset() {
    anchored_ = false;
    resetTable();
  }

  /// The state of `key`, from the memo or from lookup() (then remembered). The dense box's hit,
  /// the common case, is small enough to inline into the classifier's column walks; the rest
  /// (first use after a reset, a miss, the table) is out of line.
  template <typename Lookup>
  CellState get(const octomap::OcTreeKey& key, Lookup&& lookup) {
    if (anchored_) {
      const std::size_t i = denseIndex(key);
      if (i != kOutside && dense_[i] != 0) return static_cast<CellState>(dense_[i] - 1);
    }
    return getSlow(key, lookup);
  }

 private:
  static constexpr std::size_t kDenseX = 128, kDenseY = 128, kDenseZ = 64;
  static constexpr std::size_t kOutside = ~std::size_t{0};

  // The dense array's index of `key` (z fastest: the classifier walks columns), or kOutside.
  std::size_t denseIndex(const octomap::OcTreeKey& key) const {
    // Unsigned differences: keys below the box's corner wrap to large values.
    const unsigned dx = static_cast<unsigned>(key[0]) - origin_[0];
    const unsigned dy = static_cast<unsigned>(key[1]) - origin_[1];
    const unsigned dz = static_cast<unsigned>(key[2]) - origin_[2];
    if (dx >= kDenseX || dy >= kDenseY || dz >= kDenseZ) return kOutside;
    return (dx * kDenseY + dy) * kDenseZ + dz;
  }

  template <typename Lookup>
  __attribute__((noinline)) CellState getSlow(const octomap::OcTreeKey& key, Lookup&& lookup) {
    if (!dense_.empty()) {
      if (!anchored_) anchor(key);
      const std::size_t i = denseIndex(key);
      if (i != kOutside) {
        // 0 = not looked up, else state + 1.
        std::uint8_t& v = dense_[i];
        if (v != 0) return static_cast<CellState>(v - 1);
        const CellState s = lookup();
        v = static_cast<std::uint8_t>(static_cast<std::uint8_t>(s) + 1);
        return s;
      }
    }
    const std::uint64_t packed =
        (std::uint64_t{key[0]} << 32) | (std::uint64_t{key[1]} << 16) | std::uint64_t{key[2]};
    std::size_t h = static_cast<std::size_t>((packed * 0x9E3779B97F4A7C15ull) >> (64 - bits_));
    for (;;) {
      Slot& s = slots_[h];
      if (s.generation != generation_) {
        if (4 * used_ >= 3 * size_) {
          if (!reset_when_full_) return lookup();
          resetTable();  // the dense box keeps its voxels
          return getSlow(key, lookup);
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

  void resetTable() {
    used_ = 0;
    if (++generation_ == 0) {
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }

  void anchor(const octomap::OcTreeKey& key) {
    origin_[0] = static_cast<unsigned>(key[0]) - kDenseX / 2;
    origin_[1] = static_cast<unsigned>(key[1]) - kDenseY / 2;
    origin_[2] = static_cast<unsigned>(key[2]) - kDenseZ / 2;
    std::fill(dense_.begin(), dense_.end(), std::uint8_t{0});
    anchored_ = true;
  }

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
  std::vector<std::uint8_t> dense_;
  unsigned origin_[3] = {0, 0, 0};
  bool anchored_ = false;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_CELL_MEMO_H_
