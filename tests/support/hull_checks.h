#ifndef GG_TESTS_SUPPORT_HULL_CHECKS_H_
#define GG_TESTS_SUPPORT_HULL_CHECKS_H_

// Exact, independent checks of the hull's invariants on the millimetre sites. Shared by the
// unit tests and the fuzz target, so it uses no test framework: every check returns an empty
// string on success and a description of the first violation otherwise.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gg/hull/delaunay_2d.h"
#include "gg/hull/hull_config.h"
#include "gg/hull/hull_input.h"
#include "gg/hull/labeled_polygon.h"
#include "gg/hull/site_point.h"

namespace gg::test {

__extension__ using Int128 = __int128;

using hull::SitePoint;

enum class Side { kInside, kOnBoundary, kOutside };

inline int sign(std::int64_t v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

/// True when q lies on the closed segment [a, b].
inline bool onSegment(const SitePoint& a, const SitePoint& b, const SitePoint& q) {
  return hull::orient2d(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}

/// Exact side of q with respect to the closed polygon `ring` (any orientation, >= 3 vertices).
inline Side sideOf(const std::vector<SitePoint>& ring, const SitePoint& q) {
  const std::size_t n = ring.size();
  bool in = false;
  for (std::size_t i = 0; i < n; ++i) {
    const SitePoint& a = ring[i];
    const SitePoint& b = ring[(i + 1) % n];
    if (onSegment(a, b, q)) return Side::kOnBoundary;
    if ((a.y > q.y) != (b.y > q.y)) {
      // The edge crosses the horizontal line through q; count it when it crosses right of q.
      const std::int64_t o = hull::orient2d(a, b, q);
      if ((b.y > a.y) ? (o > 0) : (o < 0)) in = !in;
    }
  }
  return in ? Side::kInside : Side::kOutside;
}

/// Exact intersection test of two closed segments.
inline bool segmentsIntersect(const SitePoint& p1, const SitePoint& p2, const SitePoint& q1,
                              const SitePoint& q2) {
  const int d1 = sign(hull::orient2d(q1, q2, p1));
  const int d2 = sign(hull::orient2d(q1, q2, p2));
  const int d3 = sign(hull::orient2d(p1, p2, q1));
  const int d4 = sign(hull::orient2d(p1, p2, q2));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return onSegment(q1, q2, p1) || onSegment(q1, q2, p2) || onSegment(p1, p2, q1) ||
         onSegment(p1, p2, q2);
}

/// Twice the signed area (> 0 for counter-clockwise).
inline Int128 doubledArea(const std::vector<SitePoint>& ring) {
  Int128 a = 0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i)
    a += hull::orient2d(ring[0], ring[i], ring[i + 1]);
  return a;
}

/// Simple polygon: >= 3 distinct vertices, adjacent edges meet only at their shared vertex,
/// non-adjacent edges do not touch. O(n²).
inline std::string simplicityProblem(const std::vector<SitePoint>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return "fewer than 3 vertices";
  std::set<std::pair<int, int>> seen;
  for (const SitePoint& p : ring) {
    if (!seen.insert({p.x, p.y}).second) return "repeated vertex";
  }
  for (std::size_t i = 0; i < n; ++i) {
    const SitePoint& a = ring[i];
    const SitePoint& b = ring[(i + 1) % n];
    const SitePoint& c = ring[(i + 2) % n];
    // Adjacent edges a→b, b→c overlap when c backtracks along a→b (or a lies on b→c).
    if (onSegment(a, b, c) || onSegment(b, c, a)) return "adjacent edges overlap";
    for (std::size_t j = i + 2; j < n; ++j) {
      if ((j + 1) % n == i) continue;  // edge j is adjacent to edge i (wraps around)
      if (segmentsIntersect(a, b, ring[j], ring[(j + 1) % n])) {
        std::ostringstream os;
        os << "edges " << i << " and " << j << " intersect";
        return os.str();
      }
    }
  }
  return "";
}

/// Polygon vertices converted back to millimetres (exact for snapped vertices).
inline std::vector<SitePoint> toSites(const hull::LabeledPolygon& polygon) {
  std::vector<SitePoint> ring;
  for (const Vec2& v : polygon.vertices) {
    ring.push_back({hull::snapToMillimetres(v.x()), hull::snapToMillimetres(v.y())});
  }
  return ring;
}

/// Naive reference of the narrow-gap rule (narrow_gap_filter.h): for every passable vertex, walk
/// to the obstacle vertices on both sides and measure between them: their straight distance
/// (opening, when there are two distinct ones and the run's chain is at most half the
/// perimeter) or the chain summed edge by edge. O(n²).
inline std::vector<std::uint8_t> naiveNarrowGapFlags(const std::vector<Vec2>& v,
                                                     const std::vector<PointLabel>& labels,
                                                     double gap, hull::NarrowGapMeasure measure) {
  const std::size_t n = v.size();
  std::vector<std::uint8_t> flags(n, 0);
  const auto passable = [&](std::size_t i) {
    return labels[i] == PointLabel::kSuccessful || labels[i] == PointLabel::kUnknown;
  };
  const auto edge = [&](std::size_t i) { return (v[(i + 1) % n] - v[i]).norm(); };
  const auto obstacles = std::count_if(labels.begin(), labels.end(), [](PointLabel l) {
    return l != PointLabel::kSuccessful && l != PointLabel::kUnknown;
  });
  double perimeter = 0.0;
  for (std::size_t k = 0; k < n; ++k) perimeter += edge(k);
  for (std::size_t i = 0; i < n; ++i) {
    if (!passable(i)) continue;
    double length = perimeter;
    if (obstacles > 0) {
      std::size_t b = i;
      while (passable(b)) b = (b + n - 1) % n;
      std::size_t f = i;
      while (passable(f)) f = (f + 1) % n;
      // Chain from obstacle vertex b forward to the next one.
      double chain = 0.0;
      std::size_t k = b;
      do {
        chain += edge(k);
        k = (k + 1) % n;
      } while (passable(k));
      const bool short_side = chain <= perimeter - chain;
      length = measure == hull::NarrowGapMeasure::kOpening && obstacles >= 2 && short_side
                   ? (v[f] - v[b]).norm()
                   : chain;
    }
    flags[i] = length < gap ? 1 : 0;
  }
  return flags;
}

/// Checks every documented property of `polygon` = buildHull(points, config).
inline std::string hullProblem(const std::vector<hull::HullPoint>& points,
                               const hull::HullConfig& config,
                               const hull::LabeledPolygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (polygon.labels.size() != n || polygon.blocked.size() != n) return "size mismatch";
  const std::vector<hull::HullPoint> kept = hull::downsample(points, config);
  const hull::HullSites sites = hull::snapSites(kept, config.label_precedence);
  const hull::Triangulation dt = hull::delaunay(sites.points);
  const std::vector<SitePoint> ring = toSites(polygon);
  const std::size_t m = sites.points.size();

  // Vertices are sites (exactly snapped), carry the site's label and never repeat.
  std::set<std::pair<int, int>> on_ring;
  for (std::size_t i = 0; i < n; ++i) {
    if (hull::toMetres(ring[i].x) != polygon.vertices[i].x() ||
        hull::toMetres(ring[i].y) != polygon.vertices[i].y()) {
      return "vertex not on the millimetre grid";
    }
    const auto it = std::lower_bound(sites.points.begin(), sites.points.end(), ring[i]);
    if (it == sites.points.end() || *it != ring[i]) return "vertex is not a site";
    if (sites.labels[static_cast<std::size_t>(it - sites.points.begin())] != polygon.labels[i]) {
      return "vertex label differs from its site's label";
    }
    if (!on_ring.insert({ring[i].x, ring[i].y}).second) return "repeated vertex";
  }
  if (n > 0 && !(ring[0] == *std::min_element(ring.begin(), ring.end()))) {
    return "ring does not start at its smallest vertex";
  }

  if (dt.triangles.empty()) {
    const std::size_t expected = std::min<std::size_t>(m, 2);
    if (n != expected) return "degenerate hull has the wrong number of vertices";
    if (n >= 1 && ring[0] != sites.points.front()) return "degenerate hull: wrong first vertex";
    if (n == 2 && ring[1] != sites.points.back()) return "degenerate hull: wrong last vertex";
    for (const SitePoint& s : sites.points) {
      if (n == 2 && !onSegment(ring[0], ring[1], s)) return "site off the degenerate segment";
    }
  } else {
    const std::string simple = simplicityProblem(ring);
    if (!simple.empty()) return "not simple: " + simple;
    if (doubledArea(ring) <= 0) return "not counter-clockwise";
    for (const SitePoint& s : sites.points) {
      if (sideOf(ring, s) == Side::kOutside) return "a site lies outside the hull";
    }
    // Maximal erosion: a ring edge longer than R must have its inner triangle's third vertex on
    // the ring (otherwise the chi-shape would have eroded it).
    // (from, to, third vertex) of every directed triangle edge, sorted for lookups.
    std::vector<std::array<int, 3>> third;
    third.reserve(3 * dt.triangles.size());
    for (const hull::Triangle& t : dt.triangles) {
      for (int i = 0; i < 3; ++i) third.push_back({t.v[(i + 1) % 3], t.v[(i + 2) % 3], t.v[i]});
    }
    std::sort(third.begin(), third.end());
    const auto r_mm = static_cast<std::int64_t>(std::round(config.max_edge_length * 1000.0));
    const auto id = [&sites](const SitePoint& p) {
      return static_cast<int>(std::lower_bound(sites.points.begin(), sites.points.end(), p) -
                              sites.points.begin());
    };
    for (std::size_t i = 0; i < n; ++i) {
      const SitePoint& a = ring[i];
      const SitePoint& b = ring[(i + 1) % n];
      const std::array<int, 3> key = {id(a), id(b), -1};
      const auto it = std::lower_bound(third.begin(), third.end(), key);
      if (it == third.end() || (*it)[0] != key[0] || (*it)[1] != key[1]) {
        return "ring edge is not a triangulation edge";
      }
      if (hull::squaredDistance(a, b) <= r_mm * r_mm) continue;
      const SitePoint& c = sites.points[static_cast<std::size_t>((*it)[2])];
      if (on_ring.count({c.x, c.y}) == 0) return "a ring edge longer than R could be eroded";
    }
  }

  // Raw input points are within a cell diagonal (plus the snapping) of the hull.
  if (n >= 3) {
    const double slack = std::sqrt(2.0) * config.downsample_cell + 2e-3;
    for (const hull::HullPoint& p : points) {
      if (!hull::isUsableHullPosition(p.position)) continue;
      const SitePoint q{hull::snapToMillimetres(p.position.x()),
                        hull::snapToMillimetres(p.position.y())};
      if (sideOf(ring, q) != Side::kOutside) continue;
      double d = 1e300;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = polygon.vertices[i];
        const Vec2 ab = polygon.vertices[(i + 1) % n] - a;
        const double t =
            std::clamp((p.position - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        d = std::min(d, (p.position - (a + t * ab)).norm());
      }
      if (d > slack) return "a raw input point lies far outside the hull";
    }
  }

  const std::vector<std::uint8_t> flags = naiveNarrowGapFlags(
      polygon.vertices, polygon.labels, config.narrow_gap_length, config.narrow_gap_measure);
  if (flags != polygon.blocked) return "blocked flags differ from the naive narrow-gap rule";
  return "";
}

}  // namespace gg::test

#endif  // GG_TESTS_SUPPORT_HULL_CHECKS_H_
