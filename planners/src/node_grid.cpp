#include "gg/planners/node_grid.h"

#include <algorithm>
#include <cmath>

namespace gg::planners {
namespace {

constexpr int kMaxCellsPerSide = 256;

}  // namespace

void NodeGrid::reset(const Vec2& centre, const Vec2& half_extent, double cell) {
  const double extent = 2.0 * half_extent.cwiseAbs().maxCoeff();
  cell_ = std::max({cell, extent / kMaxCellsPerSide, 1e-6});
  min_ = centre - half_extent.cwiseAbs();
  nx_ = std::clamp(static_cast<int>(std::ceil(2.0 * std::abs(half_extent.x()) / cell_)), 1,
                   kMaxCellsPerSide);
  ny_ = std::clamp(static_cast<int>(std::ceil(2.0 * std::abs(half_extent.y()) / cell_)), 1,
                   kMaxCellsPerSide);
  const std::size_t count = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (buckets_.size() < count) buckets_.resize(count);
  for (std::vector<Vec2>& b : buckets_) b.clear();
}

int NodeGrid::column(double x) const {
  // Clamped in double before the conversion, so that far or non-finite points stay defined.
  const double c = std::floor((x - min_.x()) / cell_);
  return c >= nx_ - 1 ? nx_ - 1 : c > 0.0 ? static_cast<int>(c) : 0;
}

int NodeGrid::row(double y) const {
  const double r = std::floor((y - min_.y()) / cell_);
  return r >= ny_ - 1 ? ny_ - 1 : r > 0.0 ? static_cast<int>(r) : 0;
}

void NodeGrid::add(const Vec2& p) {
  buckets_[static_cast<std::size_t>(row(p.y())) * nx_ + column(p.x())].push_back(p);
}

bool NodeGrid::anyWithin(const Vec2& q, double radius) const {
  const int cx = column(q.x()), cy = row(q.y());
  for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y) {
    for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
      for (const Vec2& p : buckets_[static_cast<std::size_t>(y) * nx_ + x]) {
        if ((p - q).norm() < radius) return true;
      }
    }
  }
  return false;
}

}  // namespace gg::planners
