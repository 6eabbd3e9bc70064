#include "gg/planners/support/vch_pruning.h"

#include <cmath>

namespace gg::planners {

std::vector<VchPoint> pruneCarriedVch(const std::vector<VchPoint>& points, const VchWindow& w) {
  std::vector<VchPoint> kept;
  kept.reserve(points.size());
  for (const VchPoint& p : points) {
    const double dx = std::abs(p.position.x() - w.centre.x());
    const double dy = std::abs(p.position.y() - w.centre.y());
    // Negated comparisons also drop points with a non-finite coordinate.
    if (!(dx <= w.half_x + w.margin && dy <= w.half_y + w.margin)) continue;
    if (!(dx <= w.half_x && dy <= w.half_y)) {
      kept.push_back({p.position, PointLabel::kBeyondWindow});
    } else if (p.label == PointLabel::kSuccessful || p.label == PointLabel::kOccupied) {
      kept.push_back(p);
    }
  }
  return kept;
}

}  // namespace gg::planners
