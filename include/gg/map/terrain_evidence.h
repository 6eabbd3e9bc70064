#ifndef GG_MAP_TERRAIN_EVIDENCE_H_
#define GG_MAP_TERRAIN_EVIDENCE_H_

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "gg/common/types.h"

namespace gg::map {

/// What the LiDAR's rays say about the floor at a resolution finer than the voxel map: per cell
/// of an x/y grid, the lowest height at which a ray passed over the cell without ending in it,
/// and the lowest return in it.
///
/// **Why.** A voxel map places a floor's edge only to within a voxel: the 0.3 m voxel that
/// straddles the rim of a pit holds floor (the rim's returns) up to 0.3 m beyond the rim, and
/// the pit's floor just inside the rim is in the rim's shadow, so the voxel map cannot tell the
/// robot standing with a wheel over the pit from the robot standing on the rim. The rays that
/// graze the rim and fall into the pit pass over the cells beyond it *below the floor's height*,
/// which no floor allows: that, at 0.1 m cells and with the exact heights of the rays, is
/// evidence of a drop where the voxel map shows floor (DSVP reads its terrain map from points
/// for the same reason). StateClassifier uses it (see MapConfig::terrain_resolution).
///
/// Heights and positions are in the map frame (OccupancyMap::toLocal), so that far coordinates
/// keep their precision. The grid is sparse: tiles of kTile x kTile cells, allocated where a ray
/// passes, in a table of tile pointers over the box of the tiles in use (grown on demand), so a
/// lookup is two index computations and no hashing. Not copyable; OccupancyMap holds one per
/// map and shares it between its copies. Not thread safe for writes; const queries may run
/// concurrently.
class TerrainEvidence {
 public:
  /// Cells of a tile along each axis.
  static constexpr int kTile = 16;
  /// Evidence of one cell; +infinity where there is none.
  struct Cell {
    float pass_min = std::numeric_limits<float>::infinity();  ///< Lowest ray pass (m).
    float hit_min = std::numeric_limits<float>::infinity();   ///< Lowest return (m).
  };
  /// Integer cell coordinates.
  struct Index {
    std::int64_t x = 0, y = 0;
  };

  /// @param resolution cell edge (m), > 0.
  explicit TerrainEvidence(double resolution);

  double resolution() const { return resolution_; }
  /// The cell holding map-frame coordinate `v` on one axis.
  std::int64_t index(double v) const;
  /// Centre of cell `i` on one axis.
  double centre(std::int64_t i) const { return (static_cast<double>(i) + 0.5) * resolution_; }

  /// Adds one ray from the sensor `origin` to `end`; `hit` is true when the ray ended in a return
  /// at `end` (false: a miss, the ray ran on to `end` without one). Only descending rays are
  /// recorded (a ray rising from the sensor passes above every floor the robot can reach). Cells
  /// whose evidence changed by more than `change_tolerance` (m) are appended to `changed`.
  void insertRay(const Vec3& origin, const Vec3& end, bool hit, double change_tolerance,
                 std::vector<Index>& changed);

  /// The evidence of a cell (a default Cell where there is none).
  Cell at(std::int64_t ix, std::int64_t iy) const;
  /// The lowest pass over any cell of the tiles meeting the box [lo, hi] (map frame); +infinity
  /// when none. A cheap bound: no cell in the box has a pass below it.
  float lowestPass(const Vec2& lo, const Vec2& hi) const;
  /// True when nothing was recorded.
  bool empty() const { return tiles_ == 0; }

 private:
  struct Tile {
    std::array<Cell, kTile * kTile> cells;
    float pass_min = std::numeric_limits<float>::infinity();
  };
  static std::int64_t tileOf(std::int64_t i);
  // The tile (tx, ty), or null where none is allocated.
  const Tile* findTile(std::int64_t tx, std::int64_t ty) const;
  // The tile (tx, ty), allocated (and the table grown) when missing.
  Tile& tile(std::int64_t tx, std::int64_t ty);
  Cell& cell(std::int64_t ix, std::int64_t iy, Tile*& tile);
  void noteHit(std::int64_t ix, std::int64_t iy, double z, double tol, std::vector<Index>& out);

  double resolution_;
  // Row-major table of nx_ x ny_ tile pointers; entry (i, j) is tile (tx0_ + i, ty0_ + j).
  std::vector<std::unique_ptr<Tile>> table_;
  std::int64_t tx0_ = 0, ty0_ = 0, nx_ = 0, ny_ = 0;
  std::size_t tiles_ = 0;
  // The last tile written, which the next cell of a ray almost always lies in.
  Tile* last_ = nullptr;
  std::int64_t last_tx_ = 0, last_ty_ = 0;
};

}  // namespace gg::map

#endif  // GG_MAP_TERRAIN_EVIDENCE_H_
