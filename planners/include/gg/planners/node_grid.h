#ifndef GG_PLANNERS_NODE_GRID_H_
#define GG_PLANNERS_NODE_GRID_H_

#include <cstddef>
#include <vector>

#include "gg/common/types.h"

namespace gg::planners {

/// Whether a planar graph node lies within a distance of a point: a uniform grid of buckets over
/// the planning window, so that the minimum-vertex-spacing test of every sampling attempt scans
/// the 3 x 3 buckets around the point instead of every node (a nearest-node scan per attempt,
/// tens of thousands per solve in a saturated window, was a tenth of the exploration loop).
///
/// Exact: anyWithin() is true exactly when some added point p has (p - q).norm() < radius, for
/// any radius up to the cell size. Points and queries outside the grid are clamped into its
/// border buckets, which keeps that guarantee (clamping never separates two points less than a
/// cell apart by more than one bucket). Not thread safe.
class NodeGrid {
 public:
  /// Forgets every point and lays the grid over centre +- half_extent with square cells of at
  /// least `cell` m (larger when the window would need more than 256 cells per side).
  void reset(const Vec2& centre, const Vec2& half_extent, double cell);
  /// Adds a point.
  void add(const Vec2& p);
  /// True when an added point lies strictly within `radius` of `q`; requires radius <= cell().
  bool anyWithin(const Vec2& q, double radius) const;
  double cell() const { return cell_; }

 private:
  int column(double x) const;
  int row(double y) const;

  std::vector<std::vector<Vec2>> buckets_;  // row-major, nx_ x ny_; storage kept across resets
  Vec2 min_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_NODE_GRID_H_
