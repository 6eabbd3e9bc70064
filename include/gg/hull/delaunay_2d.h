#ifndef GG_HULL_DELAUNAY_2D_H_
#define GG_HULL_DELAUNAY_2D_H_

#include <array>
#include <vector>

#include "gg/hull/site_point.h"

namespace gg::hull {

/// A triangle of a Triangulation.
struct Triangle {
  /// Site ids in counter-clockwise order (strictly positive area).
  std::array<int, 3> v{};
  /// nbr[i] is the triangle across the edge opposite v[i], i.e. the edge
  /// v[(i + 1) % 3] → v[(i + 2) % 3]; -1 when that edge lies on the convex hull.
  std::array<int, 3> nbr{-1, -1, -1};
};

/// A Delaunay triangulation of integer sites.
///
/// `sites` holds the distinct input points sorted lexicographically (x, then y); a site's index
/// is its id. When the input is already sorted and free of duplicates (as snapSites() returns
/// it), ids equal input indices.
struct Triangulation {
  std::vector<SitePoint> sites;
  std::vector<Triangle> triangles;
};

/// Delaunay triangulation of the sites: a sweep over the sorted sites with Lawson flips, exact
/// integer predicates (orientation in 64 bits, in-circle in 128 bits) and the cocircular rule
/// below, so the result is the triangle set of delaunayVoronoi() (the reference it is tested
/// against). Faster on the hull's site counts (bench_hull, medians side by side: 0.13 vs
/// 0.47 ms for 493 sites, 1.39 vs 2.49 ms for 1970, 7.1 vs 9.6 ms for 6858). Sites whose
/// bounding box is wider than 2^29 mm (536 km), beyond the 128-bit in-circle test, are
/// triangulated by delaunayVoronoi().
///
/// Cocircular sites (common: the hull's sites sit on a 0.5 m lattice) make the triangulation
/// ambiguous; each maximal cocircular polygon is split by a fan from its smallest site id, which
/// makes the triangle set a function of the point set alone (input order never matters). Any
/// split of a cocircular polygon is Delaunay. The order of the triangles is unspecified.
///
/// Defined results for degenerate input: fewer than 3 distinct points or all points collinear
/// give no triangles (the sites are still returned). Duplicates are removed.
///
/// Thread-safe (no shared state). O(n log n) expected.
/// @param[in] points millimetre points, |coordinate| <= 1e9 (kMaxHullCoordinate in mm).
Triangulation delaunay(const std::vector<SitePoint>& points);

/// Delaunay triangulation as the dual of Boost.Polygon's Voronoi diagram of the sites: the
/// reference of delaunay() and its fallback for very wide site sets.
///
/// Boost.Polygon's predicates are exact on integer input and it merges the Voronoi vertices of
/// cocircular sites, so a Voronoi vertex of degree k stands for k cocircular sites (a convex
/// k-gon). That polygon is split into k − 2 triangles by a fan from its smallest site id, which
/// makes the triangulation a function of the point set alone (input order never matters). Any
/// split of a cocircular polygon is Delaunay.
///
/// Defined results for degenerate input: fewer than 3 distinct points or all points collinear
/// give no triangles (the sites are still returned). Duplicates are removed.
///
/// Boost.Polygon merges two Voronoi vertices whose double coordinates agree within 128 ULPs.
/// For non-cocircular sites that is possible only for near-cocircular configurations whose
/// circle centres differ by less than that; the merged polygon is then triangulated by exact
/// ear clipping (the fan when it is strictly convex), so the result is always a valid
/// triangulation, Delaunay up to that tolerance.
///
/// Thread-safe (no shared state). O(n log n).
/// @param[in] points millimetre points, |coordinate| <= 1e9 (kMaxHullCoordinate in mm).
Triangulation delaunayVoronoi(const std::vector<SitePoint>& points);

}  // namespace gg::hull

#endif  // GG_HULL_DELAUNAY_2D_H_
