// The hull polygon on the millimetre lattice, with per-edge data for the gain loops (internal).
#ifndef GG_SRC_GAIN_LATTICE_POLYGON_H_
#define GG_SRC_GAIN_LATTICE_POLYGON_H_

#include <cstdint>
#include <vector>

#include "gg/gain/gain_config.h"
#include "gg/gain/lattice.h"
#include "gg/gain/point_in_polygon.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain::detail {

/// One polygon edge: its endpoints, bounding box and whether the robot's view passes it.
struct LatticeEdge {
  LatticePoint a;
  LatticePoint b;
  std::int64_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // bounding box, inclusive
  bool passable = false;
};

/// A LabeledPolygon rounded to the lattice. Edge i joins vertex i to vertex i + 1 (mod n); a
/// polygon with fewer than 3 vertices has no edges (it is degenerate: no interior, nothing to
/// cross).
class LatticePolygon {
 public:
  /// @throws std::invalid_argument for a non-finite or out-of-range vertex, or label/blocked
  /// arrays whose sizes differ from the vertex count.
  /// `beyond_window_passable`: beyond_window vertices let the view through as well.
  void assign(const hull::LabeledPolygon& polygon, EdgePassability passability,
              bool beyond_window_passable = false);

  const std::vector<LatticePoint>& vertices() const { return vertices_; }
  const std::vector<LatticeEdge>& edges() const { return edges_; }
  /// True when the polygon is simple: >= 3 vertices, no zero-length edge, adjacent edges meet
  /// only at their shared vertex and other edges do not meet at all (exact).
  bool simple() const { return simple_; }
  /// Bounding box of the vertices (inclusive); meaningless when there are no vertices.
  std::int64_t minX() const { return min_x_; }
  std::int64_t minY() const { return min_y_; }
  std::int64_t maxX() const { return max_x_; }
  std::int64_t maxY() const { return max_y_; }

  /// pointInPolygon() on this polygon.
  PolygonSide side(const LatticePoint& p) const { return pointInPolygon(vertices_, p); }

  /// The rule for a segment from v that meets no edge: it leaves the hull at v itself, through
  /// the edges nearest to v, so it passes when every edge at the minimum (exact) distance is
  /// passable. A polygon without edges passes everything. O(edges).
  bool exitPassable(const LatticePoint& v) const;

 private:
  bool computeSimple() const;

  std::vector<LatticePoint> vertices_;
  std::vector<LatticeEdge> edges_;
  bool simple_ = false;
  std::int64_t min_x_ = 0, min_y_ = 0, max_x_ = 0, max_y_ = 0;
};

}  // namespace gg::gain::detail

#endif  // GG_SRC_GAIN_LATTICE_POLYGON_H_
