#include "lattice_polygon.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "exact_geometry.h"

namespace gg::gain::detail {
namespace {

bool vertexPassable(const hull::LabeledPolygon& p, std::size_t i, bool beyond_window_passable) {
  return p.passable(i) ||
         (beyond_window_passable && p.blocked[i] == 0 && p.labels[i] == PointLabel::kBeyondWindow);
}

// Closed segments [a, b] and [c, d] share a point (exact).
bool segmentsMeet(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c,
                  const LatticePoint& d) {
  const std::int64_t o1 = orient(a, b, c);
  const std::int64_t o2 = orient(a, b, d);
  if ((o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0)) return false;
  const std::int64_t o3 = orient(c, d, a);
  const std::int64_t o4 = orient(c, d, b);
  if ((o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0)) return false;
  if (o1 == 0 && o2 == 0) {
    // Collinear: the projections on both axes must overlap.
    return std::max(std::min(a.x, b.x), std::min(c.x, d.x)) <=
               std::min(std::max(a.x, b.x), std::max(c.x, d.x)) &&
           std::max(std::min(a.y, b.y), std::min(c.y, d.y)) <=
               std::min(std::max(a.y, b.y), std::max(c.y, d.y));
  }
  return true;
}

}  // namespace

void LatticePolygon::assign(const hull::LabeledPolygon& polygon, EdgePassability passability,
                            bool beyond_window_passable) {
  const std::size_t n = polygon.vertices.size();
  if (polygon.labels.size() != n || polygon.blocked.size() != n) {
    throw std::invalid_argument("GraphGain: LabeledPolygon has " + std::to_string(n) +
                                " vertices but " + std::to_string(polygon.labels.size()) +
                                " labels and " + std::to_string(polygon.blocked.size()) +
                                " blocked flags");
  }
  vertices_.clear();
  edges_.clear();
  for (const Vec2& v : polygon.vertices) {
    if (!isLatticeRepresentable(v)) {
      throw std::invalid_argument("GraphGain: hull vertex (" + std::to_string(v.x()) + ", " +
                                  std::to_string(v.y()) +
                                  ") is non-finite or beyond the lattice range");
    }
    vertices_.push_back(toLattice(v));
  }
  if (n > 0) {
    min_x_ = max_x_ = vertices_[0].x;
    min_y_ = max_y_ = vertices_[0].y;
    for (const LatticePoint& p : vertices_) {
      min_x_ = std::min(min_x_, p.x);
      max_x_ = std::max(max_x_, p.x);
      min_y_ = std::min(min_y_, p.y);
      max_y_ = std::max(max_y_, p.y);
    }
  }
  if (n >= 3) {
    edges_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i + 1 == n ? 0 : i + 1;
      LatticeEdge& e = edges_[i];
      e.a = vertices_[i];
      e.b = vertices_[j];
      e.x0 = std::min(e.a.x, e.b.x);
      e.x1 = std::max(e.a.x, e.b.x);
      e.y0 = std::min(e.a.y, e.b.y);
      e.y1 = std::max(e.a.y, e.b.y);
      const bool pi = vertexPassable(polygon, i, beyond_window_passable);
      const bool pj = vertexPassable(polygon, j, beyond_window_passable);
      e.passable = passability == EdgePassability::kBoth ? (pi && pj) : (pi || pj);
    }
  }
  simple_ = computeSimple();
}

bool LatticePolygon::computeSimple() const {
  const std::size_t n = vertices_.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const LatticePoint& prev = vertices_[(i + n - 1) % n];
    const LatticePoint& cur = vertices_[i];
    const LatticePoint& next = vertices_[(i + 1) % n];
    if (cur == next) return false;
    // Adjacent edges overlap beyond their shared vertex only when the path folds back on itself.
    if (orient(prev, cur, next) == 0 &&
        (prev.x - cur.x) * (next.x - cur.x) + (prev.y - cur.y) * (next.y - cur.y) > 0) {
      return false;
    }
  }
  // Sweep in x: only edges whose x-ranges overlap can meet.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [this](std::uint32_t l, std::uint32_t r) {
    return edges_[l].x0 < edges_[r].x0 || (edges_[l].x0 == edges_[r].x0 && l < r);
  });
  for (std::size_t oi = 0; oi < n; ++oi) {
    const std::uint32_t i = order[oi];
    const LatticeEdge& e = edges_[i];
    for (std::size_t oj = oi + 1; oj < n && edges_[order[oj]].x0 <= e.x1; ++oj) {
      const std::uint32_t j = order[oj];
      const LatticeEdge& f = edges_[j];
      if (f.y1 < e.y0 || f.y0 > e.y1) continue;
      const bool adjacent = (i + 1) % n == j || (j + 1) % n == i;
      if (adjacent) continue;  // handled by the fold-back test above
      if (segmentsMeet(e.a, e.b, f.a, f.b)) return false;
    }
  }
  return true;
}

bool LatticePolygon::exitPassable(const LatticePoint& v) const {
  bool pass = true;
  bool have = false;
  Distance2 best;
  for (const LatticeEdge& e : edges_) {
    const Distance2 d = squaredDistance(v, e.a, e.b);
    const int s = have ? compare(d, best) : -1;
    if (s < 0) {
      best = d;
      have = true;
      pass = e.passable;
    } else if (s == 0) {
      pass = pass && e.passable;
    }
  }
  return pass;
}

}  // namespace gg::gain::detail
