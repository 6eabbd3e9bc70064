#include "gg/hull/delaunay_2d.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <cstdint>

#include "delaunay_links.h"
#include <boost/polygon/voronoi.hpp>

// This is the only translation unit that includes Boost.Polygon.

namespace gg::hull {
namespace {

__extension__ using Int128 = __int128;

// Strict convexity of a cyclic vertex sequence: every turn strictly to the same side, and the
// boundary winds once (exactly one lexicographic (y, x) local minimum). Returns +1 for a CCW
// convex polygon, -1 for a CW one and 0 otherwise.
int convexOrientation(const std::vector<SitePoint>& sites, const std::vector<int>& ring) {
  const std::size_t k = ring.size();
  int sign = 0;
  int minima = 0;
  const auto below = [](const SitePoint& a, const SitePoint& b) {
    return a.y < b.y || (a.y == b.y && a.x < b.x);
  };
  for (std::size_t i = 0; i < k; ++i) {
    const SitePoint& a = sites[ring[(i + k - 1) % k]];
    const SitePoint& b = sites[ring[i]];
    const SitePoint& c = sites[ring[(i + 1) % k]];
    const std::int64_t o = orient2d(a, b, c);
    const int s = o > 0 ? 1 : (o < 0 ? -1 : 0);
    if (s == 0 || (sign != 0 && s != sign)) return 0;
    sign = s;
    if (below(b, a) && below(b, c)) ++minima;
  }
  return minima == 1 ? sign : 0;
}

// Closed point-in-triangle test for a CCW triangle (a, b, c).
bool inClosedTriangle(const SitePoint& a, const SitePoint& b, const SitePoint& c,
                      const SitePoint& p) {
  return orient2d(a, b, p) >= 0 && orient2d(b, c, p) >= 0 && orient2d(c, a, p) >= 0;
}

// Fallback for a merged Voronoi vertex whose sites are not a strictly convex polygon (see the
// header). Exact, deterministic ear clipping: the ear taken is the first one found scanning from
// the smallest site id. Quadratic in k, which is tiny.
void earClip(const std::vector<SitePoint>& sites, std::vector<int>& poly,
             std::vector<Triangle>& out) {
  Int128 area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    area2 += orient2d(sites[poly[0]], sites[poly[i]], sites[poly[(i + 1) % poly.size()]]);
  }
  if (area2 == 0) return;
  if (area2 < 0) std::reverse(poly.begin(), poly.end());
  while (poly.size() >= 3) {
    const std::size_t m = poly.size();
    const std::size_t start =
        static_cast<std::size_t>(std::min_element(poly.begin(), poly.end()) - poly.begin());
    bool clipped = false;
    for (std::size_t step = 0; step < m && !clipped; ++step) {
      const std::size_t i = (start + step) % m;
      const int a = poly[(i + m - 1) % m];
      const int b = poly[i];
      const int c = poly[(i + 1) % m];
      if (orient2d(sites[a], sites[b], sites[c]) <= 0) continue;
      bool empty = true;
      for (int j : poly) {
        if (j == a || j == b || j == c) continue;
        if (inClosedTriangle(sites[a], sites[b], sites[c], sites[j])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({{a, b, c}, {-1, -1, -1}});
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    // No ear means a degenerate (self-overlapping) sequence; emit nothing more for it.
    if (!clipped) return;
  }
}

// Splits the polygon of the sites around one Voronoi vertex into triangles.
void splitVertexPolygon(const std::vector<SitePoint>& sites, std::vector<int>& ring,
                        std::vector<Triangle>& out) {
  // Consecutive repeats cannot come from a valid diagram; drop them defensively.
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  if (ring.size() < 3) return;
  const int orientation = convexOrientation(sites, ring);
  if (orientation == 0) {
    earClip(sites, ring, out);
    return;
  }
  if (orientation < 0) std::reverse(ring.begin(), ring.end());
  // A CCW fan from the smallest id: every triangle of a cocircular polygon is Delaunay, and
  // fixing the apex by id makes the split independent of how the diagram was built.
  std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    out.push_back({{ring[0], ring[i], ring[i + 1]}, {-1, -1, -1}});
  }
}

}  // namespace

namespace detail {

// Fills Triangle::nbr by pairing each directed edge (a, b) with its twin (b, a). Edges are
// bucketed by their start site (counting sort), so a lookup scans one vertex's few edges: O(n).
void linkNeighbours(std::size_t num_sites, std::vector<Triangle>& triangles) {
  std::vector<int> offsets(num_sites + 1, 0);
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) ++offsets[static_cast<std::size_t>(t.v[(i + 1) % 3]) + 1];
  }
  for (std::size_t s = 0; s < num_sites; ++s) offsets[s + 1] += offsets[s];
  struct OutEdge {
    int to;
    int tri;
  };
  std::vector<OutEdge> edges(static_cast<std::size_t>(offsets[num_sites]));
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t ti = 0; ti < triangles.size(); ++ti) {
    const Triangle& t = triangles[ti];
    for (int i = 0; i < 3; ++i) {
      const auto from = static_cast<std::size_t>(t.v[(i + 1) % 3]);
      edges[static_cast<std::size_t>(fill[from]++)] = {t.v[(i + 2) % 3], static_cast<int>(ti)};
    }
  }
  for (Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      const int a = t.v[(i + 1) % 3];
      const auto b = static_cast<std::size_t>(t.v[(i + 2) % 3]);
      t.nbr[i] = -1;
      for (int e = offsets[b]; e < offsets[b + 1]; ++e) {
        if (edges[static_cast<std::size_t>(e)].to == a) {
          t.nbr[i] = edges[static_cast<std::size_t>(e)].tri;
          break;
        }
      }
    }
  }
}

}  // namespace detail

Triangulation delaunayVoronoi(const std::vector<SitePoint>& points) {
  Triangulation dt;
  dt.sites = points;
  const auto strictly_sorted = [](const std::vector<SitePoint>& v) {
    return std::adjacent_find(v.begin(), v.end(), [](const SitePoint& a, const SitePoint& b) {
             return !(a < b);
           }) == v.end();
  };
  if (!strictly_sorted(dt.sites)) {
    std::sort(dt.sites.begin(), dt.sites.end());
    dt.sites.erase(std::unique(dt.sites.begin(), dt.sites.end()), dt.sites.end());
  }
  const std::size_t n = dt.sites.size();
  if (n < 3) return dt;

  namespace bp = boost::polygon;
  std::vector<bp::point_data<int>> input;
  input.reserve(n);
  for (const SitePoint& s : dt.sites) input.emplace_back(s.x, s.y);
  bp::voronoi_diagram<double> vd;
  bp::construct_voronoi(input.begin(), input.end(), &vd);
  // No Voronoi vertex: all sites are collinear (n >= 3 here), so there is no triangle.
  if (vd.num_vertices() == 0) return dt;

  dt.triangles.reserve(2 * n);
  std::vector<int> ring;
  ring.reserve(16);
  for (const auto& vertex : vd.vertices()) {
    ring.clear();
    // rot_next() walks the edges around the vertex; each edge's cell is one of its sites.
    const auto* first = vertex.incident_edge();
    const auto* e = first;
    do {
      ring.push_back(static_cast<int>(e->cell()->source_index()));
      e = e->rot_next();
    } while (e != first && ring.size() <= n);
    splitVertexPolygon(dt.sites, ring, dt.triangles);
  }
  detail::linkNeighbours(n, dt.triangles);
  return dt;
}

}  // namespace gg::hull
