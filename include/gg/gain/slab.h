#ifndef GG_GAIN_SLAB_H_
#define GG_GAIN_SLAB_H_

#include <cstdint>
#include <optional>

#include "gg/common/types.h"

namespace gg::gain {

/// A range of map z levels: voxel centres (k + 1/2) * resolution for k in [first, last].
struct LevelRange {
  std::int64_t first = 0;
  std::int64_t last = -1;
  std::int64_t count() const { return last >= first ? last - first + 1 : 0; }
};

/// DSVP's z slab of a viewpoint at height z: the map levels whose centre lies in
/// [z - below, z + above) and, when a window is given, in [window.min.z, window.max.z). Shared
/// by both gain methods so that their counts refer to the same voxels.
/// @pre resolution > 0 and all inputs finite.
LevelRange slabLevels(double z, double resolution, double below, double above,
                      const std::optional<Aabb>& window);

}  // namespace gg::gain

#endif  // GG_GAIN_SLAB_H_
