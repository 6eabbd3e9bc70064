#include "gg/planners/support/failure_cell_filter.h"

#include <cmath>

namespace gg::planners {

void FailureCellFilter::reset(const HullDownsampling& grid) {
  cells_.clear();
  cell_ = grid.cell;
  // The label at precedence position 0 gets the highest rank, as hull::precedenceRanks().
  for (std::size_t i = 0; i < grid.precedence.size(); ++i) {
    rank_[static_cast<std::size_t>(grid.precedence[i])] = static_cast<int>(3 - i);
  }
}

FailureCellFilter::Decision FailureCellFilter::offer(const Vec2& p, PointLabel label,
                                                     std::size_t next_index) {
  // Any finite coordinate has a cell (64-bit keys): the ranker hands the hull map-frame points,
  // and map frames are shifted by whole metres, so world-frame cells are the hull's cells.
  if (!(cell_ > 0.0) || !std::isfinite(p.x()) || !std::isfinite(p.y())) {
    return {Action::kAppend, next_index};
  }
  const double cx = std::floor(p.x() / cell_), cy = std::floor(p.y() / cell_);
  if (!(std::abs(cx) < 1e15 && std::abs(cy) < 1e15)) return {Action::kAppend, next_index};
  const auto l = static_cast<std::size_t>(label);
  const int rank = l < rank_.size() ? rank_[l] : -1;
  const std::pair<std::int64_t, std::int64_t> key(static_cast<std::int64_t>(cx),
                                                  static_cast<std::int64_t>(cy));
  const auto [it, inserted] = cells_.try_emplace(key, Kept{next_index, rank, p});
  if (inserted) return {Action::kAppend, next_index};
  Kept& kept = it->second;
  const bool wins =
      rank > kept.rank ||
      (rank == kept.rank &&
       (p.x() < kept.position.x() || (p.x() == kept.position.x() && p.y() < kept.position.y())));
  if (!wins) return {Action::kDrop, kept.index};
  kept.rank = rank;
  kept.position = p;
  return {Action::kReplace, kept.index};
}

}  // namespace gg::planners
