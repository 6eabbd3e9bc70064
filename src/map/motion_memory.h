#ifndef GG_MAP_MOTION_MEMORY_H_
#define GG_MAP_MOTION_MEMORY_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <utility>

#include <octomap/OcTree.h>

#include "gg/map/state_classifier.h"

// The per-thread memory of classified motions behind StateClassifier::classifyMotion.
namespace gg::map::detail {

// A motion of one classifier: its end points, yaw and sample spacing, bit for bit.
struct MotionKey {
  std::array<std::uint64_t, 8> bits;
  bool operator==(const MotionKey& o) const { return bits == o.bits; }
};

struct MotionKeyHash {
  std::size_t operator()(const MotionKey& k) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const std::uint64_t b : k.bits) h = (h ^ b) * 0x100000001b3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

// Motions remembered on this thread for one classifier and map: the result and the map revision
// at which it was computed. Cleared when another classifier or map asks, when the map forgets
// voxels (forgetRevision), and when it holds kMaxMotions.
struct MotionMemory {
  static constexpr std::size_t kMaxMotions = std::size_t{1} << 18;
  std::uint64_t owner = 0;
  const octomap::OcTree* tree = nullptr;
  std::uint64_t forget = 0;
  std::unordered_map<MotionKey, std::pair<MotionResult, std::uint64_t>, MotionKeyHash> motions;
};

inline MotionMemory& motionMemory() {
  thread_local MotionMemory memory;
  return memory;
}

inline std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace gg::map::detail

#endif  // GG_MAP_MOTION_MEMORY_H_
