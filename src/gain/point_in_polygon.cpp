#include "gg/gain/point_in_polygon.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "exact_geometry.h"

namespace gg::gain {

const char* toString(PolygonSide s) {
  switch (s) {
    case PolygonSide::kInside:
      return "inside";
    case PolygonSide::kOnBoundary:
      return "on_boundary";
    case PolygonSide::kOutside:
      return "outside";
  }
  return "invalid";
}

PolygonSide pointInPolygon(const std::vector<LatticePoint>& ring, const LatticePoint& p) {
  const std::size_t n = ring.size();
  if (n < 3) return PolygonSide::kOutside;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const LatticePoint& a = ring[j];
    const LatticePoint& b = ring[i];
    const std::int64_t o = detail::orient(a, b, p);
    if (o == 0 && p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) &&
        p.y >= std::min(a.y, b.y) && p.y <= std::max(a.y, b.y)) {
      return PolygonSide::kOnBoundary;
    }
    // PNPOLY: p.x < a.x + (p.y - a.y)(b.x - a.x) / (b.y - a.y), multiplied out by (b.y - a.y).
    if ((a.y > p.y) != (b.y > p.y) && (b.y > a.y ? o > 0 : o < 0)) inside = !inside;
  }
  return inside ? PolygonSide::kInside : PolygonSide::kOutside;
}

PolygonSide pointInPolygon(const hull::LabeledPolygon& polygon, const Vec2& p) {
  std::vector<LatticePoint> ring;
  ring.reserve(polygon.vertices.size());
  for (const Vec2& v : polygon.vertices) {
    if (!isLatticeRepresentable(v)) {
      throw std::invalid_argument("pointInPolygon: polygon vertex (" + std::to_string(v.x()) +
                                  ", " + std::to_string(v.y()) +
                                  ") is non-finite or beyond the lattice range");
    }
    ring.push_back(toLattice(v));
  }
  if (!isLatticeRepresentable(p)) return PolygonSide::kOutside;
  return pointInPolygon(ring, toLattice(p));
}

}  // namespace gg::gain
