#ifndef GG_GAIN_GRAPH_GAIN_H_
#define GG_GAIN_GRAPH_GAIN_H_

#include <cstdint>
#include <memory>

#include "gg/gain/gain_config.h"
#include "gg/gain/gain_evaluator.h"

namespace gg::gain {

/// Graph Gain (Sun et al., "Concave-Hull Induced Graph-Gain for Fast and Robust Robotic
/// Exploration", RA-L 2023; the paper's Algorithms 3 and 4): the unexplored volume a viewpoint
/// can see through the passable edges of the concave hull P_ch, without any ray cast.
///
/// @par Definition (every choice pinned)
/// All geometry is exact on the millimetre lattice (see lattice.h): the viewpoint v and the hull
/// vertices are rounded to it, and cell centres lie on it (the cell size is an even number of
/// millimetres).
/// - Cells: the centres c = ((i + 1/2) s, (j + 1/2) s) of the global grid of size s
///   (`cell_size_m`, default the map resolution, i.e. OctoMap's key grid) with
///   |c - v|^2 <= range^2 (horizontal distance, closed disc) and c in the window [min, max).
/// - A cell counts when pointInPolygon(c) is kOutside (cells on the boundary never count) and
///   the segment S = (v, c], half-open at the viewpoint, leaves the hull through a passable
///   edge under `crossing_rule`. An edge (closed segment) is crossed when it meets S; an edge
///   overlapping S collinearly is crossed at the overlap's point nearest v.
/// - Edge passability (`edge_passability`): both endpoints LabeledPolygon::passable(), or at
///   least one. With `beyond_window_passable` a vertex labelled beyond_window (and not blocked)
///   is passable too: the window's edge then stops the view no more than a frontier does.
/// - Known cells (`known_cell_weight` w): a counted cell whose column the map knows
///   (GainContext::known) adds w instead of 1. w = 1 is the paper: the hull alone decides.
/// - `nearest`: the crossed edges at the smallest parameter along S decide. Several tie only
///   when S passes through a point shared by several edges (a hull vertex, or a crossing of a
///   non-simple ring); the cell then counts only when every tied edge is passable. This rule
///   is symmetric, so it does not depend on the indexing or rotation of the polygon.
/// - `first_in_order`: the crossed edge of smallest index (edge i joins vertex i to i + 1). It
///   keeps Algorithm 4's dependence on the indexing, and nothing else of its letter: the
///   crossing test is the closed one above (Algorithm 4's strict sign test misses segments
///   through a vertex or along an edge, and the edges through a viewpoint on the boundary),
///   cells on the boundary never count (Algorithm 3's PNPOLY counts some, by edge
///   orientation), the exit rule below applies (Algorithm 4 returns nothing, i.e. no gain, when
///   no edge passes its test), and Algorithm 4's loop over (P_i, P_{i-1}) starts with the
///   closing edge (P_0, P_{n-1}) when read as PNPOLY's loop.
///   tests/gain/paper_literal_gain.h is Algorithms 3-4 as printed, and test_paper_literal.cpp
///   shows case by case where they and the default differ.
/// - `any`: the cell counts when some crossed edge is passable (the official code).
/// - No crossed edge: possible only when v is not strictly inside. S then leaves the hull at v
///   itself, and the cell counts when every edge nearest to v (exact distance; the edges
///   through v when v is on the boundary) is passable. A viewpoint outside the hull (the
///   down-sampling can leave a node there) thus sees outward through its nearest hull edge.
/// - Degenerate hulls (fewer than 3 vertices) have no interior and no edge: every cell in range
///   counts.
/// - Gain = counted (weighted) columns x z levels (slabLevels(): DSVP's slab at the map resolution,
/// in the
///   window) x s^2 x map resolution (m^3). It is 0 when that volume is below
///   `min_effective_gain` x resolution^3, the same threshold as Unknown Gain.
///
/// @par Algorithm
/// prepare() rasterises inside/boundary/outside once per hull (scanline, exact), and tests the
/// hull for simplicity. evaluate() gathers the edges near v, sorts their endpoint directions
/// around v and, per outside cell, tests only the edges whose angular span covers the cell's
/// direction (all near edges on a vertex direction). For `nearest` with v strictly inside a
/// simple hull the nearest edge is constant between two vertex directions, so it is computed
/// once per angular interval. The result is identical to the direct O(cells x edges) loop.
class GraphGain final : public GainEvaluator {
 public:
  using Config = GainConfig;

  /// @param[in] map_resolution the OctoMap resolution (m): z levels, volume and threshold.
  /// @throws gg::ConfigError when the config is invalid, or the cell size (the map resolution
  /// when `cell_size_m` is 0) is not an even whole number of millimetres.
  GraphGain(const GainConfig& config, double map_resolution);
  ~GraphGain() override;
  GraphGain(const GraphGain&) = delete;
  GraphGain& operator=(const GraphGain&) = delete;

  const char* name() const override { return "graph"; }
  /// Copies the hull to the lattice and rasterises it over the window (or the hull's bounding
  /// box). @throws std::invalid_argument without a hull, with mismatched label arrays or with
  /// a vertex beyond ±kMaxLatticeCoordinate.
  void prepare(const GainContext& context) override;
  GainValue evaluate(const Vec3& viewpoint) override;

  /// Counted 2-D cells (columns) of a viewpoint, before z levels and threshold, with known cells
  /// weighted by `known_cell_weight` (rounded to the nearest whole number).
  std::int64_t countColumns(const Vec3& viewpoint);
  /// Cell edge in millimetres.
  std::int64_t cellSizeMm() const;
  /// Whether the prepared hull is a simple polygon (enables the per-interval cache).
  bool hullIsSimple() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gg::gain

#endif  // GG_GAIN_GRAPH_GAIN_H_
