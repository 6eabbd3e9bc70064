#include "gg/planners/support/vch_memory.h"

#include <cmath>
#include <stdexcept>

namespace gg::planners {

VchMemory::VchMemory(double cell) : cell_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw std::invalid_argument("VchMemory: the cell must be a finite number > 0");
  }
}

VchMemory::Key VchMemory::keyOf(const Vec3& p) const {
  return Key(static_cast<std::int64_t>(std::floor(p.x() / cell_)),
             static_cast<std::int64_t>(std::floor(p.y() / cell_)),
             static_cast<std::int64_t>(std::floor(p.z() / cell_)));
}

void VchMemory::record(const std::vector<VchPoint>& vch) {
  for (const VchPoint& p : vch) {
    if (p.label != PointLabel::kSuccessful && p.label != PointLabel::kOccupied) continue;
    if (!p.position.allFinite()) continue;
    const auto [it, inserted] = cells_.try_emplace(keyOf(p.position), p);
    // Occupied wins over successful and stays; otherwise the first point of a cell stays, so
    // the store does not drift as later graphs put nodes elsewhere in the cell.
    if (!inserted && p.label == PointLabel::kOccupied &&
        it->second.label != PointLabel::kOccupied) {
      it->second = p;
    }
  }
}

void VchMemory::appendNear(const VchWindow& window, std::vector<VchPoint>* out) const {
  const double hx = window.half_x + window.margin, hy = window.half_y + window.margin;
  for (const auto& [key, p] : cells_) {
    if (std::abs(p.position.x() - window.centre.x()) <= hx &&
        std::abs(p.position.y() - window.centre.y()) <= hy) {
      out->push_back(p);
    }
  }
}

}  // namespace gg::planners
