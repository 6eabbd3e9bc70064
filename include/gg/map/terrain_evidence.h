#ifndef GG_MAP_TERRAIN_EVIDENCE_H_
#define GG_MAP_TERRAIN_EVIDENCE_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "gg/common/types.h"

namespace gg::map {

/// What the LiDAR's rays say about the floor and the obstacles at a resolution finer than the
/// voxel map: per cell of an x/y grid, the lowest height at which a ray passed over the cell
/// without ending in it, the lowest return in it, and the heights of its returns to kBin.
///
/// **Why.** A voxel map places a floor's edge only to within a voxel: the 0.3 m voxel that
/// straddles the rim of a pit holds floor (the rim's returns) up to 0.3 m beyond the rim, and
/// the pit's floor just inside the rim is in the rim's shadow, so the voxel map cannot tell the
/// robot standing with a wheel over the pit from the robot standing on the rim. The rays that
/// graze the rim and fall into the pit pass over the cells beyond it *below the floor's height*,
/// which no floor allows: that, at 0.1 m cells and with the exact heights of the rays, is
/// evidence of a drop where the voxel map shows floor (DSVP reads its terrain map from points
/// for the same reason). Likewise a door jamb that covers a tenth of a 0.3 m voxel, whose voxel
/// the rays through the door made free, still holds the jamb's returns in its 0.1 m cells.
/// StateClassifier uses both (see MapConfig::terrain_resolution).
///
/// The heights of the returns are kept as a bit mask per cell, bit k for the band
/// [(b + k) kBin, (b + k + 1) kBin) where b is the tile's first bin: kBins bins from
/// kBinsBelowSensor bins below the sensor of the first ray that reached the tile (3.2 m, from
/// 2 m below that sensor to 1.2 m above it, which holds the body's heights on every floor a
/// ground robot reaches from there; returns outside it are not binned).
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
  /// Height of a return bin (m).
  static constexpr double kBin = 0.05;
  /// Return bins per cell (the bits of Cell::hit_bins).
  static constexpr int kBins = 64;
  /// Bins below the first sensor that reached a tile.
  static constexpr int kBinsBelowSensor = 40;
  /// A tile reached by a ray from a sensor more than this (m) above or below the sensor it was
  /// set up for starts afresh for the new one (issue 23): the evidence is of one level, the one
  /// the robot last looked at it from. A cell's lowest pass and return are a floor's, and a deck
  /// above an observed floor would otherwise keep the floor's (0 m under the garage's middle
  /// deck: every pose there a drop, its cars' sides proven free, their returns outside the bins).
  /// Half a storey: more than a floor's relief within the sensor's range in the single-storey
  /// worlds measured (railing room, office, outdoor, default world: trajectories unchanged).
  static constexpr double kRebase = 1.5;
  /// Evidence of one cell; +infinity (or no bit) where there is none.
  struct Cell {
    float pass_min = std::numeric_limits<float>::infinity();  ///< Lowest ray pass (m).
    float hit_min = std::numeric_limits<float>::infinity();   ///< Lowest return (m).
    std::uint64_t hit_bins = 0;  ///< Bins holding returns (see the class comment).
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
  /// whose heights changed by more than `change_tolerance` (m), or that gained a return bin, are
  /// appended to `changed`.
  void insertRay(const Vec3& origin, const Vec3& end, bool hit, double change_tolerance,
                 std::vector<Index>& changed);

  /// Records that cell (ix, iy) is free at height `z`, as a ray passing over it there would (the
  /// body of a robot standing on it: OccupancyMap::insertFootprintPass); `sensor_z` places a new
  /// tile's bins as insertRay's origin does. The cell is appended to `changed` when its lowest
  /// pass fell.
  void insertPass(std::int64_t ix, std::int64_t iy, double z, double sensor_z,
                  std::vector<Index>& changed);

  /// The evidence of a cell (a default Cell where there is none).
  Cell at(std::int64_t ix, std::int64_t iy) const;
  /// The height band [z, z + kBin) that bit k of cell (ix, iy)'s hit_bins stands for starts at
  /// z = binBottom(ix, iy, k); NaN where the cell's tile does not exist.
  double binBottom(std::int64_t ix, std::int64_t iy, int k) const;
  /// The returns under a disc, gathered in one pass (StateClassifier's body check).
  struct DiscReturns {
    /// Union of the hit_bins of the cells whose squares the disc overlaps (touching is no
    /// overlap), bit k for the bin [(bin0 + k) kBin, (bin0 + k + 1) kBin). A tile whose bins
    /// start elsewhere is shifted into these; its bins beyond them are dropped.
    std::uint64_t bins = 0;
    std::int64_t bin0 = 0;
    /// The lowest of the floor returns (see returnsUnder; +infinity when none) and their count.
    float floor_min = std::numeric_limits<float>::infinity();
    int floor_count = 0;
    /// True when one of those cells holds a return in a bin lying wholly within [z0, z1]: a
    /// surface in the body of a robot whose footprint is the disc, known to a cell and a bin.
    /// (The union loses nothing here: some cell has a bit in the band iff the union has.)
    bool inBand(double z0, double z1) const;
  };
  /// The returns under the disc of radius `radius` around `c` (map frame). Its floor returns
  /// are the lowest returns of the cells whose centres lie within the disc, where they lie in
  /// [lo, hi].
  DiscReturns returnsUnder(const Vec2& c, double radius, double lo, double hi) const;
  /// The returns along a motion: as returnsUnder for every disc of radius `radius` centred on
  /// the segment [a, b], conservatively (bins and floor returns of a superset of the cells whose
  /// centres lie within `radius` plus half a cell diagonal of the segment), so nothing a disc on
  /// the segment meets is missing and its lowest floor return is at most theirs.
  DiscReturns returnsAlong(const Vec2& a, const Vec2& b, double radius, double lo, double hi) const;
  /// The lowest pass over any cell of the tiles meeting the box [lo, hi] (map frame); +infinity
  /// when none. A cheap bound: no cell in the box has a pass below it.
  float lowestPass(const Vec2& lo, const Vec2& hi) const;
  /// True when nothing was recorded.
  bool empty() const { return tiles_ == 0; }
  /// Calls fn(ix, iy) for every cell of [ix0, ix1] x [iy0, iy1] whose square the disc of
  /// `radius` around `c` (map frame) overlaps (touching is no overlap, as in the ground truth's
  /// body check), row by row, until fn returns false; returns false when fn stopped it.
  template <typename Fn>
  bool forEachCellOverlapping(std::int64_t ix0, std::int64_t ix1, std::int64_t iy0,
                              std::int64_t iy1, const Vec2& c, double radius, Fn&& fn) const {
    const double half = 0.5 * resolution_, r2 = radius * radius;
    for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
      const double dx = std::max(0.0, std::abs(c.x() - centre(ix)) - half);
      for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
        const double dy = std::max(0.0, std::abs(c.y() - centre(iy)) - half);
        if (dx * dx + dy * dy < r2 && !fn(ix, iy)) return false;
      }
    }
    return true;
  }

 private:
  struct Tile {
    std::array<Cell, kTile * kTile> cells;
    float pass_min = std::numeric_limits<float>::infinity();
    std::int64_t bin0 = 0;  // global index of the bin of bit 0 (bin i: [i, i + 1) kBin)
    double base_z = 0.0;    // the sensor height its evidence is of (see kRebase)
  };
  static std::int64_t tileOf(std::int64_t i);
  // Runs visit(ix, iy, cell, bins) for every existing cell of the box [ix0, ix1] x [iy0, iy1],
  // tile by tile, and merges each tile's `bins` into `out` (shifted to out.bin0).
  template <typename Visit>
  void gather(std::int64_t ix0, std::int64_t ix1, std::int64_t iy0, std::int64_t iy1,
              DiscReturns& out, Visit&& visit) const;
  // The tile (tx, ty), or null where none is allocated.
  const Tile* findTile(std::int64_t tx, std::int64_t ty) const;
  // The tile (tx, ty), allocated (and the table grown) when missing; a new tile's bins start
  // kBinsBelowSensor below `sensor_z`. A tile of a sensor more than kRebase away is cleared and
  // set up for this one, its cells appended to `changed`.
  Tile& tile(std::int64_t tx, std::int64_t ty, double sensor_z, std::vector<Index>& changed);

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
