#include "gg/gain/slab.h"

#include <algorithm>
#include <cmath>

namespace gg::gain {

LevelRange slabLevels(double z, double resolution, double below, double above,
                      const std::optional<Aabb>& window) {
  double lo = z - below;
  double hi = z + above;
  if (window) {
    lo = std::max(lo, window->min.z());
    hi = std::min(hi, window->max.z());
  }
  // The smallest k with (k + 1/2) r >= lo and the largest with (k + 1/2) r < hi.
  LevelRange r;
  r.first = static_cast<std::int64_t>(std::ceil(lo / resolution - 0.5));
  r.last = static_cast<std::int64_t>(std::ceil(hi / resolution - 0.5)) - 1;
  return r;
}

}  // namespace gg::gain
