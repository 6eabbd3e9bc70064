// The test oracle of Graph Gain: the definition in graph_gain.h evaluated by direct loops over
// every cell and every edge, O(cells x edges) per viewpoint. It shares no code with the
// production implementation; its geometry is written differently on purpose (parametric
// intersection, 128-bit and arbitrary-precision arithmetic), so that agreement means something.
#ifndef GG_TESTS_GAIN_NAIVE_GRAPH_GAIN_H_
#define GG_TESTS_GAIN_NAIVE_GRAPH_GAIN_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <boost/multiprecision/cpp_int.hpp>

#include "gg/common/types.h"
#include "gg/gain/gain_config.h"
#include "gg/gain/gain_evaluator.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain::test {

__extension__ typedef __int128 Wide;
using Big = boost::multiprecision::cpp_int;

struct MmPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

inline std::int64_t toMm(double m) { return std::llround(m * 1000.0); }

// (a - o) x (b - o).
inline Wide cross(const MmPoint& o, const MmPoint& a, const MmPoint& b) {
  return static_cast<Wide>(a.x - o.x) * (b.y - o.y) - static_cast<Wide>(a.y - o.y) * (b.x - o.x);
}

enum class NaiveSide { kInside, kBoundary, kOutside };

// Franklin's PNPOLY written as in his paper (no boundary rule: a point on an edge goes either
// way), with the division replaced by an exact comparison of fractions. True = inside.
inline bool naivePnpoly(const std::vector<MmPoint>& ring, const MmPoint& p) {
  const std::size_t n = ring.size();
  bool c = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const MmPoint& pi = ring[i];
    const MmPoint& pj = ring[j];
    if ((pi.y > p.y) == (pj.y > p.y)) continue;
    // p.x < (pj.x - pi.x) * (p.y - pi.y) / (pj.y - pi.y) + pi.x
    const Wide lhs = static_cast<Wide>(p.x - pi.x) * (pj.y - pi.y);
    const Wide rhs = static_cast<Wide>(pj.x - pi.x) * (p.y - pi.y);
    if (pj.y - pi.y > 0 ? lhs < rhs : lhs > rhs) c = !c;
  }
  return c;
}

// Boundary first, then PNPOLY.
inline NaiveSide naiveSide(const std::vector<MmPoint>& ring, const MmPoint& p) {
  const std::size_t n = ring.size();
  if (n < 3) return NaiveSide::kOutside;
  for (std::size_t i = 0; i < n; ++i) {
    const MmPoint& a = ring[i];
    const MmPoint& b = ring[(i + 1) % n];
    if (cross(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y)) {
      return NaiveSide::kBoundary;
    }
  }
  return naivePnpoly(ring, p) ? NaiveSide::kInside : NaiveSide::kOutside;
}

// A rational number with a positive denominator.
struct Ratio {
  Wide num = 0;
  Wide den = 1;
};
inline bool lessThan(const Ratio& a, const Ratio& b) { return a.num * b.den < b.num * a.den; }
inline bool equal(const Ratio& a, const Ratio& b) { return a.num * b.den == b.num * a.den; }
inline Ratio ratio(Wide num, Wide den) { return den < 0 ? Ratio{-num, -den} : Ratio{num, den}; }

// Solves v + t (c - v) = a + u (b - a); the edge meets S = (v, c] when 0 < t <= 1 and
// 0 <= u <= 1. Parallel edges meet S only when collinear with it, at their projection nearest v.
inline std::optional<Ratio> naiveCrossing(const MmPoint& v, const MmPoint& c, const MmPoint& a,
                                          const MmPoint& b) {
  const MmPoint d{c.x - v.x, c.y - v.y};
  const MmPoint e{b.x - a.x, b.y - a.y};
  const MmPoint w{a.x - v.x, a.y - v.y};
  const Wide den = static_cast<Wide>(d.x) * e.y - static_cast<Wide>(d.y) * e.x;
  if (den != 0) {
    const Ratio t = ratio(static_cast<Wide>(w.x) * e.y - static_cast<Wide>(w.y) * e.x, den);
    const Ratio u = ratio(static_cast<Wide>(w.x) * d.y - static_cast<Wide>(w.y) * d.x, den);
    if (t.num <= 0 || t.num > t.den || u.num < 0 || u.num > u.den) return std::nullopt;
    return t;
  }
  if (static_cast<Wide>(w.x) * d.y - static_cast<Wide>(w.y) * d.x != 0) return std::nullopt;
  const Wide len2 = static_cast<Wide>(d.x) * d.x + static_cast<Wide>(d.y) * d.y;
  const Wide ta = static_cast<Wide>(w.x) * d.x + static_cast<Wide>(w.y) * d.y;
  const Wide tb = static_cast<Wide>(b.x - v.x) * d.x + static_cast<Wide>(b.y - v.y) * d.y;
  if (std::max(ta, tb) <= 0 || std::min(ta, tb) > len2) return std::nullopt;
  return Ratio{std::max<Wide>(std::min(ta, tb), 0), len2};
}

// Squared distance from v to [a, b] as an arbitrary-precision fraction.
inline void naiveDistance2(const MmPoint& v, const MmPoint& a, const MmPoint& b, Big* num,
                           Big* den) {
  const Big ex = b.x - a.x, ey = b.y - a.y, wx = v.x - a.x, wy = v.y - a.y;
  const Big len2 = ex * ex + ey * ey;
  const Big dot = ex * wx + ey * wy;
  if (len2 == 0 || dot <= 0) {
    *num = wx * wx + wy * wy;
    *den = 1;
  } else if (dot >= len2) {
    const Big bx = v.x - b.x, by = v.y - b.y;
    *num = bx * bx + by * by;
    *den = 1;
  } else {
    const Big cr = ex * wy - ey * wx;
    *num = cr * cr;
    *den = len2;
  }
}

// Calls f(c) for every cell centre c of the global grid of size s (mm) within the closed disc
// of radius r (mm) around v and inside the window [min, max), row by row.
template <typename F>
void forEachCellInRange(const MmPoint& v, std::int64_t s, std::int64_t r,
                        const std::optional<Aabb>& window, F f) {
  const std::int64_t k_lo = (v.x - r) / s - 2, k_hi = (v.x + r) / s + 2;
  const std::int64_t j_lo = (v.y - r) / s - 2, j_hi = (v.y + r) / s + 2;
  for (std::int64_t j = j_lo; j <= j_hi; ++j) {
    for (std::int64_t k = k_lo; k <= k_hi; ++k) {
      const MmPoint c{k * s + s / 2, j * s + s / 2};
      const Wide dx = c.x - v.x, dy = c.y - v.y;
      if (dx * dx + dy * dy > static_cast<Wide>(r) * r) continue;
      if (window && (c.x < toMm(window->min.x()) || c.x >= toMm(window->max.x()) ||
                     c.y < toMm(window->min.y()) || c.y >= toMm(window->max.y()))) {
        continue;
      }
      f(c);
    }
  }
}

// The Graph Gain of one viewpoint, straight from the definition. `known`: the map's known
// columns, weighted by config.known_cell_weight (needed when the weight is below 1).
inline GainValue naiveGraphGain(const hull::LabeledPolygon& polygon, const Vec3& viewpoint,
                                const GainConfig& config, double map_resolution,
                                const std::optional<Aabb>& window,
                                const KnownColumns* known = nullptr) {
  GainValue out;
  if (!viewpoint.allFinite() || std::abs(viewpoint.x()) > 1e6 || std::abs(viewpoint.y()) > 1e6) {
    return out;
  }
  const std::int64_t s = toMm(config.cell_size_m > 0 ? config.cell_size_m : map_resolution);
  const std::int64_t r = toMm(config.range_m);
  const MmPoint v{toMm(viewpoint.x()), toMm(viewpoint.y())};
  std::vector<MmPoint> ring;
  for (const Vec2& p : polygon.vertices) ring.push_back(MmPoint{toMm(p.x()), toMm(p.y())});
  const std::size_t n = ring.size();
  const std::size_t edges = n >= 3 ? n : 0;
  std::vector<bool> pass(edges);
  // A vertex is passable by its label: successful or unknown, or beyond_window when the
  // config lets the window's edge through, and never when the narrow-gap filter blocked it.
  const auto vertexPasses = [&](std::size_t i) {
    if (polygon.blocked[i] != 0) return false;
    switch (polygon.labels[i]) {
      case PointLabel::kSuccessful:
      case PointLabel::kUnknown:
        return true;
      case PointLabel::kBeyondWindow:
        return config.beyond_window_passable;
      default:
        return false;
    }
  };
  for (std::size_t i = 0; i < edges; ++i) {
    const bool a = vertexPasses(i);
    const bool b = vertexPasses((i + 1) % n);
    pass[i] = config.edge_passability == EdgePassability::kBoth ? (a && b) : (a || b);
  }
  // The exit rule: every edge nearest to v passable (computed when first needed).
  int exit_pass = -1;
  const auto exitPass = [&]() {
    if (exit_pass >= 0) return exit_pass == 1;
    bool all = true;
    Big best_num = -1, best_den = 1;
    for (std::size_t i = 0; i < edges; ++i) {
      Big num, den;
      naiveDistance2(v, ring[i], ring[(i + 1) % n], &num, &den);
      if (best_num < 0 || num * best_den < best_num * den) {
        best_num = num;
        best_den = den;
        all = pass[i];
      } else if (num * best_den == best_num * den) {
        all = all && pass[i];
      }
    }
    exit_pass = all ? 1 : 0;
    return all;
  };
  std::int64_t columns = 0, known_columns = 0;
  forEachCellInRange(v, s, r, window, [&](const MmPoint& c) {
    const Wide dx = c.x - v.x, dy = c.y - v.y;
    if (naiveSide(ring, c) != NaiveSide::kOutside) return;
    bool counts = false;
    bool found = false;
    if (dx != 0 || dy != 0) {
      std::optional<Ratio> best;
      bool best_pass = true;
      for (std::size_t i = 0; i < edges; ++i) {
        const std::optional<Ratio> t = naiveCrossing(v, c, ring[i], ring[(i + 1) % n]);
        if (!t) continue;
        if (config.crossing_rule == CrossingRule::kFirstInOrder) {
          found = true;
          counts = pass[i];
          break;
        }
        if (config.crossing_rule == CrossingRule::kAny) {
          found = true;
          counts = counts || pass[i];
          continue;
        }
        if (!best || lessThan(*t, *best)) {
          best = t;
          best_pass = pass[i];
        } else if (equal(*t, *best)) {
          best_pass = best_pass && pass[i];
        }
      }
      if (config.crossing_rule == CrossingRule::kNearest && best) {
        found = true;
        counts = best_pass;
      }
    }
    if (!found) counts = exitPass();
    if (!counts) return;
    const bool is_known =
        config.known_cell_weight < 1.0 && known != nullptr &&
        known->at(static_cast<double>(c.x) / 1000.0, static_cast<double>(c.y) / 1000.0);
    ++(is_known ? known_columns : columns);
  });
  // Counted cells: the unknown ones, and the known ones unless they are worth nothing.
  const double weighted =
      static_cast<double>(columns) + config.known_cell_weight * static_cast<double>(known_columns);
  if (config.known_cell_weight > 0.0) columns += known_columns;
  // z levels of DSVP's slab at the map resolution, within the window.
  double lo = viewpoint.z() - config.slab_below_m;
  double hi = viewpoint.z() + config.slab_above_m;
  if (window) {
    lo = std::max(lo, window->min.z());
    hi = std::min(hi, window->max.z());
  }
  const auto first = static_cast<std::int64_t>(std::ceil(lo / map_resolution - 0.5));
  const auto last = static_cast<std::int64_t>(std::ceil(hi / map_resolution - 0.5)) - 1;
  const std::int64_t levels = std::max<std::int64_t>(0, last - first + 1);
  out.cells = columns * levels;
  const double sm = static_cast<double>(s) / 1000.0;
  const double volume = weighted * static_cast<double>(levels) * (sm * sm * map_resolution);
  const double threshold =
      config.min_effective_gain * map_resolution * map_resolution * map_resolution;
  out.volume_m3 = volume < threshold ? 0.0 : volume;
  return out;
}

}  // namespace gg::gain::test

#endif  // GG_TESTS_GAIN_NAIVE_GRAPH_GAIN_H_
