// The paper's Algorithms 3 and 4 exactly as printed (Sun et al., "Concave-Hull Induced
// Graph-Gain for Fast and Robust Robotic Exploration", RA-L 2023), as a test oracle: the
// reference that test_paper_literal.cpp holds the project's default (`nearest`, graph_gain.h)
// against, case by case. Not a production rule: the project's definition differs on purpose
// wherever the printed algorithm depends on the polygon's indexing or misses a crossing.
//
// Algorithm 3 (Update Volumetric Gain), per voxel V in range of L_node:
//   if pointInPolygon(V, P_ch) = FALSE and checkIntersection(L_node, V) = True: Gain += 1
// with pointInPolygon = PNPOLY (Franklin; the paper cites Haines 1994).
// Algorithm 4 (Check Intersection), Line1 = (V, L_node):
//   for P_i, P_{i-1} iterating the two endpoints of each edge of P_ch:
//     if ((V - P_i) x (P_{i-1} - P_i)) * ((L_node - P_i) x (P_{i-1} - P_i)) < 0
//        and ((P_{i-1} - V) x (L_node - V)) * ((P_i - V) x (L_node - V)) < 0:
//       return P_i and P_{i-1} both SUCCESSFUL or UNKNOWN
// The printed loop has no statement after it; reaching its end (no edge passed both strict
// tests) gives no True, so the voxel does not count.
//
// Choices the print leaves open, pinned here:
// - Edge order: i = 0 .. n-1 with P_{-1} = P_{n-1} (PNPOLY's own loop), so the closing edge
//   (P_0, P_{n-1}) is tested first, then (P_1, P_0), (P_2, P_1), ...
// - Arithmetic: exact, on the millimetre lattice the hull and the project's gain use (the paper
//   computes in floating point; exactness makes the hand-made cases unambiguous).
// - Labels: a vertex is "SUCCESSFUL or UNKNOWN" when LabeledPolygon::passable() (so a vertex the
//   narrow-gap filter blocked counts as filtered out, as in the project).
// - Voxels: the project's cells (global grid, closed disc, window; see naive_graph_gain.h), so
//   that only the per-cell decision differs. Counts are columns (z is a common factor).
#ifndef GG_TESTS_GAIN_PAPER_LITERAL_GAIN_H_
#define GG_TESTS_GAIN_PAPER_LITERAL_GAIN_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "gain/naive_graph_gain.h"

#include "gg/common/types.h"
#include "gg/gain/gain_config.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain::test {

inline MmPoint operator-(const MmPoint& a, const MmPoint& b) {
  return MmPoint{a.x - b.x, a.y - b.y};
}

// The paper's "x": the cross product of two difference vectors (each component below 2^31).
inline Wide cross(const MmPoint& a, const MmPoint& b) {
  return static_cast<Wide>(a.x) * b.y - static_cast<Wide>(a.y) * b.x;
}

/// Algorithm 4: checkIntersection(L_node, V) on the ring with per-vertex passability.
inline bool paperCheckIntersection(const std::vector<MmPoint>& ring,
                                   const std::vector<bool>& passable, const MmPoint& node,
                                   const MmPoint& voxel) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const MmPoint& pi = ring[i];
    const MmPoint& pp = ring[prev];
    // Each cross product is below 2^63 and each product below 2^126: exact in 128 bits.
    if (cross(voxel - pi, pp - pi) * cross(node - pi, pp - pi) < 0 &&
        cross(pp - voxel, node - voxel) * cross(pi - voxel, node - voxel) < 0) {
      return passable[i] && passable[prev];
    }
  }
  return false;
}

/// Algorithm 3's test of one cell: PNPOLY says outside and Algorithm 4 says True.
inline bool paperCounts(const std::vector<MmPoint>& ring, const std::vector<bool>& passable,
                        const MmPoint& node, const MmPoint& cell) {
  return !naivePnpoly(ring, cell) && paperCheckIntersection(ring, passable, node, cell);
}

/// The millimetre ring and per-vertex passability of a hull polygon.
inline std::vector<MmPoint> paperRing(const hull::LabeledPolygon& polygon,
                                      std::vector<bool>* passable) {
  std::vector<MmPoint> ring;
  passable->clear();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    ring.push_back(MmPoint{toMm(polygon.vertices[i].x()), toMm(polygon.vertices[i].y())});
    passable->push_back(polygon.passable(i));
  }
  return ring;
}

/// Whether Algorithms 3-4 count the cell centred at `cell` for a node at `node`.
inline bool paperLiteralCellCounts(const hull::LabeledPolygon& polygon, const Vec2& node,
                                   const Vec2& cell) {
  std::vector<bool> passable;
  const std::vector<MmPoint> ring = paperRing(polygon, &passable);
  return paperCounts(ring, passable, MmPoint{toMm(node.x()), toMm(node.y())},
                     MmPoint{toMm(cell.x()), toMm(cell.y())});
}

/// Algorithm 3 for one node: the counted columns among the project's cells (GraphGain's
/// countColumns() counts the same cells under the project's rule).
inline std::int64_t paperLiteralColumns(const hull::LabeledPolygon& polygon, const Vec3& node,
                                        const GainConfig& config, double map_resolution,
                                        const std::optional<Aabb>& window) {
  std::vector<bool> passable;
  const std::vector<MmPoint> ring = paperRing(polygon, &passable);
  const std::int64_t s = toMm(config.cell_size_m > 0 ? config.cell_size_m : map_resolution);
  const MmPoint v{toMm(node.x()), toMm(node.y())};
  std::int64_t columns = 0;
  forEachCellInRange(v, s, toMm(config.range_m), window, [&](const MmPoint& c) {
    if (paperCounts(ring, passable, v, c)) ++columns;
  });
  return columns;
}

}  // namespace gg::gain::test

#endif  // GG_TESTS_GAIN_PAPER_LITERAL_GAIN_H_
