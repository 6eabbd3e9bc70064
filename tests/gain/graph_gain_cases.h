// Helpers of the hand-made Graph Gain cases (test_graph_gain.cpp, test_paper_literal.cpp): small
// labelled polygons, a 0.2 m cell config and per-cell queries of the production GraphGain.
#ifndef GG_TESTS_GAIN_GRAPH_GAIN_CASES_H_
#define GG_TESTS_GAIN_GRAPH_GAIN_CASES_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "gg/gain/graph_gain.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain::test {

constexpr PointLabel S = PointLabel::kSuccessful;
constexpr PointLabel O = PointLabel::kOccupied;
constexpr PointLabel U = PointLabel::kUnknown;

inline hull::LabeledPolygon polygon(const std::vector<Vec2>& v, const std::vector<PointLabel>& l) {
  hull::LabeledPolygon p;
  p.vertices = v;
  p.labels = l;
  p.blocked.assign(v.size(), 0);
  return p;
}

/// The polygon with its ring rotated to start at vertex `rotate` (same shape, other indexing).
inline hull::LabeledPolygon rotated(const hull::LabeledPolygon& p, std::size_t rotate) {
  hull::LabeledPolygon r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t k = (i + rotate) % p.size();
    r.vertices.push_back(p.vertices[k]);
    r.labels.push_back(p.labels[k]);
    r.blocked.push_back(p.blocked[k]);
  }
  return r;
}

// 0.2 m cells (centres at odd multiples of 0.1 m), no threshold.
inline GainConfig config(CrossingRule rule = CrossingRule::kNearest,
                         EdgePassability pass = EdgePassability::kBoth, double range = 2.0) {
  GainConfig c;
  c.range_m = range;
  c.cell_size_m = 0.2;
  c.min_effective_gain = 0.0;
  c.crossing_rule = rule;
  c.edge_passability = pass;
  return c;
}

inline std::int64_t columns(const hull::LabeledPolygon& p, const Vec2& v, const GainConfig& c,
                            const std::optional<Aabb>& window = std::nullopt) {
  GraphGain g(c, 0.3);
  GainContext ctx;
  ctx.hull = &p;
  ctx.window = window;
  g.prepare(ctx);
  return g.countColumns(Vec3(v.x(), v.y(), 0.75));
}

/// A window around the single 0.2 m cell centred at `cell`.
inline Aabb cellWindow(const Vec2& cell) {
  Aabb w;
  w.min = Vec3(cell.x() - 0.05, cell.y() - 0.05, -10);
  w.max = Vec3(cell.x() + 0.05, cell.y() + 0.05, 10);
  return w;
}

// Whether the single cell centred at `cell` counts (a window around it isolates it).
inline bool cellCounts(const hull::LabeledPolygon& p, const Vec2& v, const Vec2& cell,
                       const GainConfig& c) {
  return columns(p, v, c, cellWindow(cell)) == 1;
}

// Cell centres of the 0.2 m grid within `range` of v, as a list.
inline std::vector<Vec2> disc(const Vec2& v, double range) {
  std::vector<Vec2> out;
  for (int j = -40; j < 40; ++j) {
    for (int i = -40; i < 40; ++i) {
      const Vec2 c((i + 0.5) * 0.2, (j + 0.5) * 0.2);
      if ((c - v).squaredNorm() <= range * range + 1e-9) out.push_back(c);
    }
  }
  return out;
}

inline const std::vector<Vec2> kSquare = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};

// A 6 x 2 m room with a slit from its top edge at x = 2.9 .. 3.1; only the right wall x = 6 is
// passable. Seen from (1, 1.5), the cell (7.1, 1.5) lies behind the slit's two walls and then
// the passable right wall.
inline hull::LabeledPolygon slitRoom(std::size_t rotate) {
  return rotated(
      polygon({{0, 0}, {6, 0}, {6, 2}, {3.1, 2}, {3.1, 0.5}, {2.9, 0.5}, {2.9, 2}, {0, 2}},
              {O, S, S, O, O, O, O, O}),
      rotate);
}

}  // namespace gg::gain::test

#endif  // GG_TESTS_GAIN_GRAPH_GAIN_CASES_H_
