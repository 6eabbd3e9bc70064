#ifndef GG_WORLD_DENSE_GRID_H_
#define GG_WORLD_DENSE_GRID_H_

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "gg/common/cell_state.h"
#include "gg/common/types.h"

namespace gg::world {

using Index3 = Eigen::Vector3i;

/// A dense voxel grid of CellState aligned with OctoMap's key grid: cell boundaries lie on
/// integer multiples of the resolution, and a point maps to the global index floor(p / res),
/// computed exactly as octomap::OcTree::coordToKey does. So a ground-truth grid and an octree of
/// the same (or an integer multiple) resolution agree on which cell a point is in.
///
/// Thread safety: concurrent const access is safe; writes are not.
class DenseGrid {
 public:
  DenseGrid() = default;

  /// Builds a grid that covers the box [min, max] (expanded outward to whole cells).
  /// @throws ConfigError when the resolution is not positive or the box is empty or not finite.
  DenseGrid(double resolution, const Vec3& min, const Vec3& max, CellState fill);

  double resolution() const { return resolution_; }
  /// Number of cells along x, y and z.
  const Index3& dims() const { return dims_; }
  /// Global index (floor(coordinate / resolution)) of local cell (0, 0, 0).
  const Index3& origin() const { return origin_; }
  std::size_t size() const { return cells_.size(); }

  /// Global index of the cell containing the point (no bounds check).
  Index3 globalIndex(const Vec3& p) const {
    return Index3(static_cast<int>(std::floor(p.x() * inv_resolution_)),
                  static_cast<int>(std::floor(p.y() * inv_resolution_)),
                  static_cast<int>(std::floor(p.z() * inv_resolution_)));
  }
  /// Local index of the cell containing the point, or nullopt outside the grid.
  std::optional<Index3> localIndex(const Vec3& p) const {
    const Index3 l = globalIndex(p) - origin_;
    if (!inBounds(l)) return std::nullopt;
    return l;
  }
  bool inBounds(const Index3& l) const {
    return l.x() >= 0 && l.y() >= 0 && l.z() >= 0 && l.x() < dims_.x() && l.y() < dims_.y() &&
           l.z() < dims_.z();
  }
  std::size_t linear(const Index3& l) const {
    return (static_cast<std::size_t>(l.z()) * dims_.y() + l.y()) * dims_.x() + l.x();
  }
  CellState at(const Index3& l) const { return static_cast<CellState>(cells_[linear(l)]); }
  /// State at a local index; cells outside the grid report `outside`.
  CellState atOr(const Index3& l, CellState outside) const { return inBounds(l) ? at(l) : outside; }
  void set(const Index3& l, CellState s) { cells_[linear(l)] = static_cast<std::uint8_t>(s); }

  /// Centre of a local cell in world coordinates.
  Vec3 cellCenter(const Index3& l) const {
    return ((origin_ + l).cast<double>().array() + 0.5).matrix() * resolution_;
  }
  /// Lower corner of a local cell in world coordinates.
  Vec3 cellMin(const Index3& l) const { return (origin_ + l).cast<double>() * resolution_; }
  /// The box covered by the grid.
  Aabb bounds() const;
  /// Number of cells in the given state.
  std::size_t count(CellState s) const;
  /// Raw cell storage (x fastest, then y, then z), for fast scans.
  const std::vector<std::uint8_t>& raw() const { return cells_; }

 private:
  double resolution_ = 0.0;
  double inv_resolution_ = 0.0;
  Index3 dims_ = Index3::Zero();
  Index3 origin_ = Index3::Zero();
  std::vector<std::uint8_t> cells_;
};

}  // namespace gg::world

#endif  // GG_WORLD_DENSE_GRID_H_
