#ifndef GG_GAIN_POINT_IN_POLYGON_H_
#define GG_GAIN_POINT_IN_POLYGON_H_

#include <vector>

#include "gg/common/types.h"
#include "gg/gain/lattice.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain {

/// Where a point lies relative to a polygon.
enum class PolygonSide {
  kInside,      ///< Strictly inside (odd crossing number, not on any edge).
  kOnBoundary,  ///< On an edge or a vertex (exactly).
  kOutside      ///< Strictly outside.
};

/// Name of a side ("inside", "on_boundary", "outside").
const char* toString(PolygonSide s);

/// Point-in-polygon with PNPOLY semantics and an exact boundary rule, on the millimetre lattice.
///
/// A point on any closed edge (zero orientation and within the edge's bounding box) is
/// kOnBoundary. Every other point is classified by W. R. Franklin's PNPOLY crossing test: edge
/// (a, b) is counted when (a.y > p.y) != (b.y > p.y) and p lies strictly left of the edge's
/// crossing with the horizontal line through p; an odd count is kInside. Because the
/// comparison is done on integers (as an orientation sign), the test is exact, and for a
/// non-simple ring it is the even-odd rule. A ring with fewer than 3 vertices is degenerate
/// (empty, a point or a segment): it has no interior and no edges, so every point is kOutside.
/// O(n). Thread-safe.
PolygonSide pointInPolygon(const std::vector<LatticePoint>& ring, const LatticePoint& p);

/// The same test on a hull polygon: vertices and `p` are first rounded to the millimetre
/// lattice (the hull's vertices already lie on it, so for them this is lossless). A `p` that
/// is non-finite or beyond ±kMaxLatticeCoordinate is kOutside.
/// @throws std::invalid_argument when a vertex is non-finite or beyond ±kMaxLatticeCoordinate.
PolygonSide pointInPolygon(const hull::LabeledPolygon& polygon, const Vec2& p);

}  // namespace gg::gain

#endif  // GG_GAIN_POINT_IN_POLYGON_H_
