#include "gg/world/terrain.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace gg::world {

TerrainHeight::TerrainHeight(const TerrainSpec& spec, const Vec2& origin, const Vec2& extent)
    : spec_(spec), origin_(origin) {
  if (spec_.noise_amplitude <= 0.0) return;
  nx_ = static_cast<int>(std::ceil(extent.x() / spec_.noise_spacing)) + 2;
  ny_ = static_cast<int>(std::ceil(extent.y() / spec_.noise_spacing)) + 2;
  // The raw generator output, scaled here, so the lattice does not depend on a standard
  // library's distribution algorithm.
  std::mt19937 rng(spec_.noise_seed);
  lattice_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (double& v : lattice_) {
    const double u = static_cast<double>(rng()) / static_cast<double>(std::mt19937::max());
    v = (2.0 * u - 1.0) * spec_.noise_amplitude;
  }
}

double TerrainHeight::operator()(double x, double y) const {
  const Vec2 p = Vec2(x, y) - origin_;
  double h = spec_.slope.dot(p);
  if (lattice_.empty()) return h;
  const double gx = std::clamp(p.x() / spec_.noise_spacing, 0.0, nx_ - 1.000001);
  const double gy = std::clamp(p.y() / spec_.noise_spacing, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(gx), j = static_cast<int>(gy);
  const double fx = gx - i, fy = gy - j;
  const auto at = [this](int a, int b) { return lattice_[static_cast<std::size_t>(b) * nx_ + a]; };
  h += (1 - fx) * (1 - fy) * at(i, j) + fx * (1 - fy) * at(i + 1, j) +
       (1 - fx) * fy * at(i, j + 1) + fx * fy * at(i + 1, j + 1);
  return h;
}

}  // namespace gg::world
