#include "gg/world/known_map.h"

#include <cmath>
#include <vector>

namespace gg::world {

void observeGroundTruth(const GroundTruth& truth, const Aabb& region, map::OccupancyMap& map) {
  const DenseGrid& grid = truth.grid();
  const double res = map.resolution();
  const double gres = grid.resolution();
  std::vector<Vec3> occupied, free;
  const auto lo = [&](double v) { return std::floor(v / res); };
  for (double ix = lo(region.min.x()); (ix + 0.5) * res < region.max.x(); ++ix) {
    for (double iy = lo(region.min.y()); (iy + 0.5) * res < region.max.y(); ++iy) {
      for (double iz = lo(region.min.z()); (iz + 0.5) * res < region.max.z(); ++iz) {
        const Vec3 center((ix + 0.5) * res, (iy + 0.5) * res, (iz + 0.5) * res);
        if (!grid.localIndex(center)) continue;
        bool solid = false;
        // Sample the ground-truth cells inside this map cell at their centres.
        const int n = std::max(1, static_cast<int>(std::lround(res / gres)));
        for (int a = 0; a < n && !solid; ++a) {
          for (int b = 0; b < n && !solid; ++b) {
            for (int c = 0; c < n && !solid; ++c) {
              const Vec3 p(ix * res + (a + 0.5) * res / n, iy * res + (b + 0.5) * res / n,
                           iz * res + (c + 0.5) * res / n);
              const auto l = grid.localIndex(p);
              solid = l && grid.at(*l) != CellState::kFree;
            }
          }
        }
        (solid ? occupied : free).push_back(center);
      }
    }
  }
  map.setCells(free, CellState::kFree);
  map.setCells(occupied, CellState::kOccupied);
}

}  // namespace gg::world
