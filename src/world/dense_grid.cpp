#include "gg/world/dense_grid.h"

#include <algorithm>

#include "gg/common/config_checks.h"

namespace gg::world {

DenseGrid::DenseGrid(double resolution, const Vec3& min, const Vec3& max, CellState fill) {
  ConfigChecker check("grid");
  check.positive("resolution", resolution);
  check.require(min.allFinite() && max.allFinite(), "bounds must be finite");
  check.require((max.array() > min.array()).all(), "bounds max must exceed min on every axis");
  check.throwIfAny();
  resolution_ = resolution;
  inv_resolution_ = 1.0 / resolution;
  origin_ = globalIndex(min);
  // The cell containing `max` is included unless max lies exactly on its lower face.
  const Vec3 upper = max - Vec3::Constant(1e-9 * resolution);
  dims_ = globalIndex(upper) - origin_ + Index3::Ones();
  const double cells = static_cast<double>(dims_.x()) * dims_.y() * dims_.z();
  check.require(cells < 2.0e9, "grid would exceed 2e9 cells; use a coarser resolution");
  check.throwIfAny();
  cells_.assign(static_cast<std::size_t>(cells), static_cast<std::uint8_t>(fill));
}

Aabb DenseGrid::bounds() const {
  Aabb box;
  box.min = origin_.cast<double>() * resolution_;
  box.max = (origin_ + dims_).cast<double>() * resolution_;
  return box;
}

std::size_t DenseGrid::count(CellState s) const {
  return static_cast<std::size_t>(
      std::count(cells_.begin(), cells_.end(), static_cast<std::uint8_t>(s)));
}

}  // namespace gg::world
