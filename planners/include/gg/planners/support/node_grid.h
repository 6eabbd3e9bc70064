#ifndef GG_PLANNERS_SUPPORT_NODE_GRID_H_
#define GG_PLANNERS_SUPPORT_NODE_GRID_H_

#include <cstddef>
#include <vector>

#include "gg/common/types.h"

namespace gg::planners {

/// The planar graph's nodes for the spacing test and the nearest node: a uniform grid of buckets
/// over the planning window, so that the minimum-vertex-spacing test of every sampling attempt
/// scans the 3 x 3 buckets around the point instead of every node (a nearest-node scan per attempt,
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
  /// Index, in the order of add() since the last reset(), of the point nearest to `q` (smallest
  /// squared distance, ties to the lowest index), or -1 when no point was added: exactly the
  /// point a scan over every point would pick (nearestByScan(), the reference). A second, coarser
  /// grid of blocks (kBlockCells x kBlockCells cells) is searched in rings around `q`'s block
  /// (clamped into the grid) until no unvisited block can hold a nearer point; a query whose next
  /// ring would take the blocks searched past the number of points (at least kMinRingBlocks)
  /// scans instead.
  int nearest(const Vec2& q) const;
  /// The reference: a scan over every added point.
  int nearestByScan(const Vec2& q) const;
  /// Number of points added since the last reset().
  std::size_t size() const { return points_.size(); }
  double cell() const { return fine_.cell; }

  /// Cells per side of a block of nearest()'s grid. Samples fall anywhere in the window, often
  /// metres from a graph confined to corridors: blocks larger than the spacing cells take fewer
  /// rings to reach the nearest node.
  static constexpr int kBlockCells = 4;
  /// Blocks nearest() may always search before it scans every point instead (a 5 x 5 square).
  static constexpr std::size_t kMinRingBlocks = 25;

 private:
  struct Entry {
    Vec2 p;
    int index;
  };
  /// Row-major buckets of square cells from min_; storage kept across resets.
  struct Layer {
    double cell = 1.0;
    int nx = 0, ny = 0;
    std::vector<std::vector<Entry>> buckets;

    void reset(const Vec2& extent, double cell_size);
    int column(double x_from_min) const;
    int row(double y_from_min) const;
    std::vector<Entry>& at(int x, int y) { return buckets[static_cast<std::size_t>(y) * nx + x]; }
    const std::vector<Entry>& at(int x, int y) const {
      return buckets[static_cast<std::size_t>(y) * nx + x];
    }
  };

  Layer fine_;                // cells of the spacing, for anyWithin()
  Layer blocks_;              // blocks of kBlockCells cells, for nearest()
  std::vector<Vec2> points_;  // every point, in the order added
  Vec2 min_ = Vec2::Zero();
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_SUPPORT_NODE_GRID_H_
