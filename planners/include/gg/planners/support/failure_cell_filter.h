#ifndef GG_PLANNERS_SUPPORT_FAILURE_CELL_FILTER_H_
#define GG_PLANNERS_SUPPORT_FAILURE_CELL_FILTER_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::planners {

/// The hull's down-sampling grid, as the planner needs it to keep one failure record per cell.
/// The defaults are gg::hull::HullConfig's: 0.5 m cells aligned with the world origin, label
/// precedence occupied > beyond-window > unknown > successful.
struct HullDownsampling {
  /// Edge of the square cells (m); cell index = floor(coordinate / cell). 0 keeps every record.
  double cell = 0.5;
  /// Merge precedence, highest first; must be a permutation of the four labels.
  std::array<PointLabel, 4> precedence = {PointLabel::kOccupied, PointLabel::kBeyondWindow,
                                          PointLabel::kUnknown, PointLabel::kSuccessful};
};

/// Keeps at most one point per down-sampling cell: the one gg::hull::downsample() would keep
/// (highest label precedence, ties by the lexicographically smallest (x, y)). Because the hull's
/// down-sampling keeps, per cell, the maximum under that order over all its input points, the
/// maximum over {nodes, the kept record} equals the maximum over {nodes, every record}: the hull
/// built from the kept records is the hull built from all of them.
///
/// Cells are world-frame cells with 64-bit keys; the ranker hands the hull map-frame points
/// (OccupancyMap::frameOrigin, a whole number of metres), so they are the hull's cells too.
/// Non-finite points are never merged (the hull skips them anyway), nor are points whose cell
/// index would not fit the key (a cell far below the hull's millimetre minimum). Not
/// thread-safe.
class FailureCellFilter {
 public:
  /// What to do with an offered point.
  enum class Action {
    kAppend,   ///< A new cell (or an unmergeable point): store it as a new record.
    kReplace,  ///< It beats the cell's record: overwrite record `index`.
    kDrop      ///< The cell's record beats it (or equals it): store nothing.
  };
  struct Decision {
    Action action = Action::kAppend;
    std::size_t index = 0;  ///< The record to overwrite (kReplace).
  };

  /// Forgets every cell and adopts `grid`.
  void reset(const HullDownsampling& grid);
  /// Offers a point that would become record number `next_index` if appended.
  Decision offer(const Vec2& position, PointLabel label, std::size_t next_index);
  /// Number of occupied cells.
  std::size_t size() const { return cells_.size(); }

 private:
  struct Kept {
    std::size_t index;
    int rank;
    Vec2 position;
  };
  struct KeyHash {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& k) const {
      return std::hash<std::int64_t>()(k.first * 73856093 ^ k.second * 19349663);
    }
  };

  double cell_ = 0.0;
  std::array<int, 4> rank_{};
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, Kept, KeyHash> cells_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_SUPPORT_FAILURE_CELL_FILTER_H_
