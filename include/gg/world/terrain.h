#ifndef GG_WORLD_TERRAIN_H_
#define GG_WORLD_TERRAIN_H_

#include <vector>

#include "gg/common/types.h"

namespace gg::world {

/// Uneven ground for open worlds (`floor.slope`, `floor.noise`): every column of the world,
/// floor and whatever stands on it, is raised by the ground's height above `floor.height` there,
/// rounded to whole cells (so primitives stand on the terrain and keep their shape per column).
struct TerrainSpec {
  /// Rise per metre along x and y from the bounds' minimum corner (0.02 = 1.15 degrees).
  Vec2 slope = Vec2::Zero();
  double noise_amplitude = 0.0;  ///< Ground noise: values in [-a, a] on a lattice (m).
  double noise_spacing = 1.0;    ///< Spacing of that lattice, interpolated bilinearly (m).
  unsigned noise_seed = 1;       ///< Seed of the lattice values (std::mt19937).

  bool flat() const { return slope.isZero() && noise_amplitude == 0.0; }
};

/// The terrain's ground height above the floor at (x, y), before rounding to cells; `origin` is
/// the bounds' minimum corner (x, y). Deterministic: the lattice comes from the seed alone.
class TerrainHeight {
 public:
  TerrainHeight(const TerrainSpec& spec, const Vec2& origin, const Vec2& extent);
  double operator()(double x, double y) const;

 private:
  TerrainSpec spec_;
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> lattice_;
};

}  // namespace gg::world

#endif  // GG_WORLD_TERRAIN_H_
