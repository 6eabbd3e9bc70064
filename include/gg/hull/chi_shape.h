#ifndef GG_HULL_CHI_SHAPE_H_
#define GG_HULL_CHI_SHAPE_H_

#include <vector>

#include "gg/hull/delaunay_2d.h"

namespace gg::hull {

/// Duckham et al.'s chi-shape ("Efficient generation of simple polygons for characterizing the
/// shape of a set of points in the plane", Pattern Recognition 41(10), 2008) of a triangulation.
///
/// Starting from the convex hull, the longest boundary edge is eroded (its triangle removed)
/// while its length is strictly greater than `max_edge_length`, but only when the triangle's
/// opposite vertex is not yet on the boundary (Duckham's regularity: removing it otherwise would
/// strand that vertex or pinch the polygon). Ties in length are taken by the smaller, then the
/// larger endpoint id, so the erosion order is a total order on edges. Lengths are compared
/// exactly on the millimetre sites; R is rounded to whole millimetres.
///
/// The result is the boundary ring as site ids: one simple polygon, counter-clockwise, with no
/// repeated vertex, starting at its smallest id, with every site inside it or on it. Degenerate
/// triangulations (no triangle) give: no site → empty; one site → {0}; two or more (collinear)
/// sites → {0, n − 1}, the segment between the two extreme sites that covers all of them.
///
/// O(n log n) in the number of triangles. Thread-safe.
/// @param[in] max_edge_length R in metres, >= 0 (a NaN or negative value acts as 0).
std::vector<int> chiShape(const Triangulation& dt, double max_edge_length);

}  // namespace gg::hull

#endif  // GG_HULL_CHI_SHAPE_H_
