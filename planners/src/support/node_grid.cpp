#include "gg/planners/support/node_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gg::planners {
namespace {

constexpr int kMaxCellsPerSide = 256;
// Slack of the rings' distance bound: a point's bucket comes from a floor() of its coordinate,
// which may put a point within a few ulps of a bucket border on the other side (an ulp is 1e-9 m
// at 5e6 m, the far-coordinate problems' scale).
constexpr double kBoundSlack = 1e-6;

}  // namespace

void NodeGrid::Layer::reset(const Vec2& extent, double cell_size) {
  cell = cell_size;
  nx = std::clamp(static_cast<int>(std::ceil(extent.x() / cell)), 1, kMaxCellsPerSide);
  ny = std::clamp(static_cast<int>(std::ceil(extent.y() / cell)), 1, kMaxCellsPerSide);
  const std::size_t count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  if (buckets.size() < count) buckets.resize(count);
  for (std::vector<Entry>& b : buckets) b.clear();
}

int NodeGrid::Layer::column(double x_from_min) const {
  // Clamped in double before the conversion, so that far or non-finite points stay defined.
  const double c = std::floor(x_from_min / cell);
  return c >= nx - 1 ? nx - 1 : c > 0.0 ? static_cast<int>(c) : 0;
}

int NodeGrid::Layer::row(double y_from_min) const {
  const double r = std::floor(y_from_min / cell);
  return r >= ny - 1 ? ny - 1 : r > 0.0 ? static_cast<int>(r) : 0;
}

void NodeGrid::reset(const Vec2& centre, const Vec2& half_extent, double cell) {
  const Vec2 extent = 2.0 * half_extent.cwiseAbs();
  min_ = centre - half_extent.cwiseAbs();
  fine_.reset(extent, std::max({cell, extent.maxCoeff() / kMaxCellsPerSide, 1e-6}));
  blocks_.reset(extent, kBlockCells * fine_.cell);
  points_.clear();
}

void NodeGrid::add(const Vec2& p) {
  const int index = static_cast<int>(points_.size());
  points_.push_back(p);
  const Vec2 d = p - min_;
  fine_.at(fine_.column(d.x()), fine_.row(d.y())).push_back({p, index});
  blocks_.at(blocks_.column(d.x()), blocks_.row(d.y())).push_back({p, index});
}

bool NodeGrid::anyWithin(const Vec2& q, double radius) const {
  const Vec2 d = q - min_;
  const int cx = fine_.column(d.x()), cy = fine_.row(d.y());
  for (int y = std::max(0, cy - 1); y <= std::min(fine_.ny - 1, cy + 1); ++y) {
    for (int x = std::max(0, cx - 1); x <= std::min(fine_.nx - 1, cx + 1); ++x) {
      for (const Entry& e : fine_.at(x, y)) {
        if ((e.p - q).norm() < radius) return true;
      }
    }
  }
  return false;
}

int NodeGrid::nearestByScan(const Vec2& q) const {
  if (points_.empty()) return -1;
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const double d2 = (points_[i] - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return static_cast<int>(best);
}

int NodeGrid::nearest(const Vec2& q) const {
  if (points_.empty()) return -1;
  // A NaN query finds no point nearer than infinity: the scan's answer, the first point.
  if (!std::isfinite(q.x()) || !std::isfinite(q.y())) return nearestByScan(q);
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec2& p, int index) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && index < best)) {
      best_d2 = d2;
      best = index;
    }
  };
  const Layer& g = blocks_;
  const auto visit = [&](int x, int y) {
    for (const Entry& e : g.at(x, y)) consider(e.p, e.index);
  };
  const Vec2 d = q - min_;
  const int cx = g.column(d.x()), cy = g.row(d.y());
  // The rings stop, for a scan, once the next square would hold more blocks than there are
  // points: past that a scan costs less than the blocks it would still look at.
  const std::size_t budget = std::max<std::size_t>(points_.size(), kMinRingBlocks);
  for (int r = 0;; ++r) {
    const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
    for (int y = std::max(0, y0); y <= std::min(g.ny - 1, y1); ++y) {
      if (y == y0 || y == y1) {
        for (int x = std::max(0, x0); x <= std::min(g.nx - 1, x1); ++x) visit(x, y);
      } else {
        if (x0 >= 0) visit(x0, y);
        if (x1 < g.nx) visit(x1, y);
      }
    }
    // Every bucket not visited yet lies beyond a side of the visited square that has not reached
    // the grid's border; a point in it is at least that side's distance from q. A point or a
    // query outside the grid is kept in, or starts from, a border bucket: a point lies farther
    // out still, and a query has no unvisited bucket on its outer side.
    double bound = std::numeric_limits<double>::infinity();
    if (x0 > 0) bound = std::min(bound, d.x() - x0 * g.cell);
    if (x1 < g.nx - 1) bound = std::min(bound, (x1 + 1) * g.cell - d.x());
    if (y0 > 0) bound = std::min(bound, d.y() - y0 * g.cell);
    if (y1 < g.ny - 1) bound = std::min(bound, (y1 + 1) * g.cell - d.y());
    if (std::isinf(bound)) return best;  // every bucket visited
    bound -= kBoundSlack;
    if (best >= 0 && bound > 0.0 && bound * bound > best_d2) return best;
    const std::size_t side = 2 * static_cast<std::size_t>(r) + 3;
    if (side * side > budget) return nearestByScan(q);
  }
}

}  // namespace gg::planners
