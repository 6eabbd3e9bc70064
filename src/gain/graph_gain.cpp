#include "gg/gain/graph_gain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "angular_index.h"
#include "exact_geometry.h"
#include "inside_raster.h"
#include "lattice_polygon.h"
#include "sector_outcomes.h"

#include "gg/common/error.h"
#include "gg/gain/slab.h"

namespace gg::gain {
namespace {

using detail::ceilDiv;
using detail::floorDiv;

// The raster covers the window (DSVP: 30 x 30 m, 14,400 cells at 0.25 m); beyond this many
// cells the exact point-in-polygon test is used per cell instead.
constexpr std::int64_t kMaxRasterCells = std::int64_t{1} << 24;
// Cell-index bounds when there is no window: far beyond any lattice coordinate.
constexpr std::int64_t kNoLimit = std::int64_t{1} << 40;

// floor(sqrt(n)) for 0 <= n < 2^62.
std::int64_t isqrt(std::int64_t n) {
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(n)));
  while (r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return r;
}

// The outcome of a crossing rule over a set of candidate edges.
struct Outcome {
  bool found = false;  // some edge meets S
  bool pass = false;   // the rule lets the cell count (meaningful when found)
  bool tie = false;    // nearest: several edges at the smallest parameter
};

}  // namespace

struct GraphGain::Impl {
  GainConfig config;
  double resolution = 0.0;
  std::int64_t cell = 0;    // mm
  std::int64_t half = 0;    // mm
  std::int64_t range = 0;   // mm
  std::int64_t range2 = 0;  // mm^2
  double cell_volume = 0.0;
  double min_volume = 0.0;

  detail::LatticePolygon polygon;
  detail::InsideRaster raster;
  // known_cell_weight < 1: the raster with the cells the map knows masked out, and its mask.
  detail::InsideRaster unknown_raster;
  std::vector<std::uint8_t> known_mask;
  // What known_mask was made from: the raster's revision and the window's cells.
  const KnownColumns* mask_source = nullptr;
  std::uint64_t mask_revision = 0;
  std::int64_t mask_box[4] = {0, 0, -1, -1};
  bool prepared = false;
  std::optional<Aabb> window;
  std::int64_t wx0 = -kNoLimit, wx1 = kNoLimit, wy0 = -kNoLimit, wy1 = kNoLimit;

  // Per-viewpoint state.
  LatticePoint v;
  PolygonSide v_side = PolygonSide::kOutside;
  std::vector<std::uint32_t> near;
  detail::AngularIndex index;
  bool index_built = false;
  bool bins_built = false;
  int hint = -1;  // interval of the previous cell
  detail::SectorOutcomes sectors;
  bool sectors_ok = false;
  int sector_hint = -1;
  int exit_state = -1;  // -1: not computed yet
  bool use_cache = false;
  struct Row {
    std::int64_t j, k0, k1;  // grid row and its first and last cell in the disc and window
  };
  std::vector<Row> rows;

  void gather();
  bool nearDisc(const detail::LatticeEdge& e) const;
  bool exitPasses() {
    if (exit_state < 0) exit_state = polygon.exitPassable(v) ? 1 : 0;
    return exit_state == 1;
  }
  Outcome nearest(const LatticePoint& c, const std::uint32_t* b, const std::uint32_t* e) const;
  Outcome firstInOrder(const LatticePoint& c, const std::uint32_t* b, const std::uint32_t* e) const;
  Outcome any(const LatticePoint& c, const std::uint32_t* b, const std::uint32_t* e) const;
  bool cellCounts(const LatticePoint& c, std::int64_t dx, std::int64_t dy);
  std::int64_t columns(const Vec2& xy, const detail::InsideRaster& raster);
  // Counted columns with known cells weighted; `all` receives the unweighted count.
  double weightedColumns(const Vec2& xy, std::int64_t* all);
};

bool GraphGain::Impl::nearDisc(const detail::LatticeEdge& e) const {
  // Distance from v to the edge in double, kept with a 1 mm margin: the rounding error is
  // below 1e-6 mm, so no edge that meets the closed disc (and hence any S) is dropped.
  const double ex = static_cast<double>(e.b.x - e.a.x), ey = static_cast<double>(e.b.y - e.a.y);
  const double wx = static_cast<double>(v.x - e.a.x), wy = static_cast<double>(v.y - e.a.y);
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? (ex * wx + ey * wy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = wx - t * ex, qy = wy - t * ey;
  const double limit = static_cast<double>(range) + 1.0;
  return qx * qx + qy * qy <= limit * limit;
}

void GraphGain::Impl::gather() {
  // One pass over all edges: the edges near v (bounding box meets the square v +- range, which
  // holds every S), and PNPOLY plus the boundary test for v itself.
  const std::int64_t sx0 = v.x - range, sx1 = v.x + range;
  const std::int64_t sy0 = v.y - range, sy1 = v.y + range;
  bool inside = false;
  bool boundary = false;
  near.clear();
  const std::vector<detail::LatticeEdge>& edges = polygon.edges();
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const detail::LatticeEdge& e = edges[i];
    if (e.x1 >= sx0 && e.x0 <= sx1 && e.y1 >= sy0 && e.y0 <= sy1 && nearDisc(e)) {
      near.push_back(static_cast<std::uint32_t>(i));
    }
    const bool straddle = (e.a.y > v.y) != (e.b.y > v.y);
    const bool box = e.x0 <= v.x && v.x <= e.x1 && e.y0 <= v.y && v.y <= e.y1;
    if (!straddle && !box) continue;
    const std::int64_t o = detail::orient(e.a, e.b, v);
    if (box && o == 0) boundary = true;
    if (straddle && (e.b.y > e.a.y ? o > 0 : o < 0)) inside = !inside;
  }
  v_side = edges.empty() ? PolygonSide::kOutside
           : boundary    ? PolygonSide::kOnBoundary
           : inside      ? PolygonSide::kInside
                         : PolygonSide::kOutside;
}

Outcome GraphGain::Impl::nearest(const LatticePoint& c, const std::uint32_t* b,
                                 const std::uint32_t* e) const {
  const std::vector<detail::LatticeEdge>& edges = polygon.edges();
  Outcome o;
  detail::Fraction best;
  for (; b != e; ++b) {
    const detail::LatticeEdge& ed = edges[*b];
    detail::Fraction t;
    if (!detail::crossing(v, c, ed.a, ed.b, &t)) continue;
    const int s = o.found ? detail::compare(t, best) : -1;
    if (s < 0) {
      o.found = true;
      o.tie = false;
      o.pass = ed.passable;
      best = t;
    } else if (s == 0) {
      o.tie = true;
      o.pass = o.pass && ed.passable;
    }
  }
  return o;
}

Outcome GraphGain::Impl::firstInOrder(const LatticePoint& c, const std::uint32_t* b,
                                      const std::uint32_t* e) const {
  const std::vector<detail::LatticeEdge>& edges = polygon.edges();
  detail::Fraction t;
  for (; b != e; ++b) {
    const detail::LatticeEdge& ed = edges[*b];
    if (detail::crossing(v, c, ed.a, ed.b, &t)) return Outcome{true, ed.passable, false};
  }
  return Outcome{};
}

Outcome GraphGain::Impl::any(const LatticePoint& c, const std::uint32_t* b,
                             const std::uint32_t* e) const {
  const std::vector<detail::LatticeEdge>& edges = polygon.edges();
  Outcome o;
  detail::Fraction t;
  for (; b != e; ++b) {
    const detail::LatticeEdge& ed = edges[*b];
    if (!detail::crossing(v, c, ed.a, ed.b, &t)) continue;
    o.found = true;
    if (ed.passable) {
      o.pass = true;
      return o;
    }
  }
  return o;
}

bool GraphGain::Impl::cellCounts(const LatticePoint& c, std::int64_t dx, std::int64_t dy) {
  if ((dx == 0 && dy == 0) || near.empty()) return exitPasses();  // S meets no edge
  if (!index_built) {
    // Built on the first outside cell only: a viewpoint deep inside the hull needs none.
    index.build(polygon, v, near);
    index_built = true;
    hint = sector_hint = -1;
    sectors_ok = use_cache && sectors.build(polygon, index, v);
    bins_built = false;
  }
  if (sectors_ok) {
    const int r = sectors.classify(dx, dy, &sector_hint);
    if (r >= 0) return r == 1;
  }
  if (!bins_built) {
    index.buildBins();
    bins_built = true;
  }
  const int k = index.locate(dx, dy, hint);
  hint = k;
  const std::uint32_t* b = k < 0 ? near.data() : index.begin(k);
  const std::uint32_t* e = k < 0 ? near.data() + near.size() : index.end(k);
  Outcome o;
  switch (config.crossing_rule) {
    case CrossingRule::kNearest:
      o = nearest(c, b, e);
      break;
    case CrossingRule::kFirstInOrder:
      o = firstInOrder(c, b, e);
      break;
    case CrossingRule::kAny:
      o = any(c, b, e);
      break;
  }
  return o.found ? o.pass : exitPasses();
}

std::int64_t GraphGain::Impl::columns(const Vec2& xy, const detail::InsideRaster& raster) {
  v = toLattice(xy);
  gather();
  index_built = false;
  exit_state = -1;
  use_cache = config.crossing_rule == CrossingRule::kNearest && v_side == PolygonSide::kInside &&
              polygon.simple();
  // The rows of the disc: row j spans the cells k0..k1 (window applied).
  rows.clear();
  const std::int64_t j0 = std::max(wy0, ceilDiv(v.y - range - half, cell));
  const std::int64_t j1 = std::min(wy1, floorDiv(v.y + range - half, cell));
  for (std::int64_t j = j0; j <= j1; ++j) {
    const std::int64_t dy = j * cell + half - v.y;
    const std::int64_t rem = range2 - dy * dy;
    if (rem < 0) continue;
    const std::int64_t w = isqrt(rem);
    const std::int64_t k0 = std::max(wx0, ceilDiv(v.x - w - half, cell));
    const std::int64_t k1 = std::min(wx1, floorDiv(v.x + w - half, cell));
    if (k0 <= k1) rows.push_back(Row{j, k0, k1});
  }
  if (use_cache && raster.valid()) {
    // Strictly inside: nothing to count when the disc holds no outside cell.
    if (near.empty()) return 0;
    std::int64_t outside = 0;
    for (const Row& r : rows) outside += raster.outsideCount(r.j, r.k0, r.k1);
    if (outside == 0) return 0;
    index.build(polygon, v, near);
    index_built = true;
    bins_built = false;
    hint = sector_hint = -1;
    sectors_ok = sectors.build(polygon, index, v);
    if (sectors_ok && sectors.decided()) {
      std::int64_t count = 0;
      for (const Row& r : rows) {
        count +=
            sectors.countRow(raster, r.j, r.j * cell + half - v.y, r.k0, r.k1, cell, half - v.x);
      }
      return count;
    }
  }
  // Cell by cell.
  std::int64_t count = 0;
  for (const Row& r : rows) {
    const std::int64_t y = r.j * cell + half;
    const std::int64_t dy = y - v.y;
    if (!raster.valid()) {
      for (std::int64_t k = r.k0; k <= r.k1; ++k) {
        const LatticePoint c{k * cell + half, y};
        if (polygon.side(c) == PolygonSide::kOutside && cellCounts(c, c.x - v.x, dy)) ++count;
      }
      continue;
    }
    const std::uint8_t* row = raster.row(r.j);
    const std::int64_t rx0 = raster.x0();
    const auto width = static_cast<std::uint64_t>(raster.width());
    for (std::int64_t k = r.k0; k <= r.k1; ++k) {
      // Cells beyond the rasterised block lie outside the hull's bounding box.
      const auto i = static_cast<std::uint64_t>(k - rx0);
      if (row != nullptr && i < width && row[i] != detail::kOut) continue;
      const LatticePoint c{k * cell + half, y};
      if (cellCounts(c, c.x - v.x, dy)) ++count;
    }
  }
  return count;
}

double GraphGain::Impl::weightedColumns(const Vec2& xy, std::int64_t* all) {
  const double w = config.known_cell_weight;
  if (w == 1.0) {
    *all = columns(xy, raster);
    return static_cast<double>(*all);
  }
  const std::int64_t unknown = columns(xy, unknown_raster);
  if (w == 0.0) {
    *all = unknown;
    return static_cast<double>(unknown);
  }
  *all = columns(xy, raster);
  return static_cast<double>(unknown) + w * static_cast<double>(*all - unknown);
}

GraphGain::GraphGain(const GainConfig& config, double map_resolution)
    : impl_(std::make_unique<Impl>()) {
  config.validate();
  if (!std::isfinite(map_resolution) || map_resolution <= 0.0) {
    throw ConfigError("GraphGain: map resolution (" + std::to_string(map_resolution) +
                      ") must be a finite number > 0");
  }
  const double cell_m = config.cell_size_m > 0.0 ? config.cell_size_m : map_resolution;
  const double mm = cell_m * kLatticeUnitsPerMetre;
  const std::int64_t cell = std::llround(mm);
  if (std::abs(mm - static_cast<double>(cell)) > 1e-6 || cell <= 0 || cell % 2 != 0) {
    throw ConfigError("gain.cell_size_m: the Graph Gain cell (" + std::to_string(cell_m) +
                      " m) must be an even whole number of millimetres");
  }
  Impl& m = *impl_;
  m.config = config;
  m.resolution = map_resolution;
  m.cell = cell;
  m.half = cell / 2;
  m.range = toLatticeUnits(config.range_m);
  m.range2 = m.range * m.range;
  const double s = static_cast<double>(cell) / kLatticeUnitsPerMetre;
  m.cell_volume = s * s * map_resolution;
  m.min_volume = config.min_effective_gain * map_resolution * map_resolution * map_resolution;
}

GraphGain::~GraphGain() = default;

void GraphGain::prepare(const GainContext& context) {
  Impl& m = *impl_;
  if (context.hull == nullptr) throw std::invalid_argument("GraphGain::prepare: no hull given");
  m.prepared = false;
  m.polygon.assign(*context.hull, m.config.edge_passability, m.config.beyond_window_passable);
  m.window = context.window;
  if (m.window) {
    // Cells whose centre lies in [min, max), bounds rounded to the millimetre.
    const auto lo = [](double x) { return toLatticeUnits(std::clamp(x, -2e6, 2e6)); };
    m.wx0 = ceilDiv(lo(m.window->min.x()) - m.half, m.cell);
    m.wx1 = floorDiv(lo(m.window->max.x()) - 1 - m.half, m.cell);
    m.wy0 = ceilDiv(lo(m.window->min.y()) - m.half, m.cell);
    m.wy1 = floorDiv(lo(m.window->max.y()) - 1 - m.half, m.cell);
  } else {
    m.wx0 = m.wy0 = -kNoLimit;
    m.wx1 = m.wy1 = kNoLimit;
  }
  m.raster.build(m.polygon, m.cell, m.wx0, m.wx1, m.wy0, m.wy1, kMaxRasterCells);
  if (m.config.known_cell_weight < 1.0) {
    if (context.known == nullptr || !m.window) {
      throw std::invalid_argument(
          "GraphGain::prepare: known_cell_weight below 1 needs the window and its known columns");
    }
    // One lookup per window cell: the mask marks the cells whose column the map knows. The
    // rankings of one solve share the raster and the window, so the mask is made once for them.
    const std::int64_t box[4] = {m.wx0, m.wy0, m.wx1, m.wy1};
    if (m.mask_source != context.known || m.mask_revision != context.known->revision ||
        !std::equal(box, box + 4, m.mask_box)) {
      const std::int64_t width = m.wx1 - m.wx0 + 1, height = m.wy1 - m.wy0 + 1;
      m.known_mask.assign(static_cast<std::size_t>(std::max<std::int64_t>(0, width * height)), 0);
      std::size_t idx = 0;
      for (std::int64_t j = m.wy0; j <= m.wy1; ++j) {
        const double y = static_cast<double>(j * m.cell + m.half) / kLatticeUnitsPerMetre;
        for (std::int64_t k = m.wx0; k <= m.wx1; ++k, ++idx) {
          const double x = static_cast<double>(k * m.cell + m.half) / kLatticeUnitsPerMetre;
          m.known_mask[idx] = context.known->at(x, y) ? 1 : 0;
        }
      }
      m.mask_source = context.known;
      m.mask_revision = context.known->revision;
      std::copy(box, box + 4, m.mask_box);
    }
    if (!m.unknown_raster.build(m.polygon, m.cell, m.wx0, m.wx1, m.wy0, m.wy1, kMaxRasterCells,
                                &m.known_mask)) {
      throw std::invalid_argument(
          "GraphGain::prepare: the window is too large for the known "
          "cells' raster");
    }
  }
  m.near.reserve(m.polygon.edges().size());
  m.prepared = true;
}

std::int64_t GraphGain::countColumns(const Vec3& viewpoint) {
  Impl& m = *impl_;
  if (!m.prepared) throw std::logic_error("GraphGain: evaluate() before prepare()");
  if (!viewpoint.allFinite() || !isLatticeRepresentable(viewpoint.head<2>())) return 0;
  std::int64_t all = 0;
  return static_cast<std::int64_t>(std::llround(m.weightedColumns(viewpoint.head<2>(), &all)));
}

GainValue GraphGain::evaluate(const Vec3& viewpoint) {
  Impl& m = *impl_;
  if (!m.prepared) throw std::logic_error("GraphGain: evaluate() before prepare()");
  GainValue g;
  if (!viewpoint.allFinite() || !isLatticeRepresentable(viewpoint.head<2>())) return g;
  const std::int64_t levels = slabLevels(viewpoint.z(), m.resolution, m.config.slab_below_m,
                                         m.config.slab_above_m, m.window)
                                  .count();
  if (levels <= 0) return g;
  std::int64_t all = 0;
  const double counted = m.weightedColumns(viewpoint.head<2>(), &all);
  g.cells = all * levels;
  const double volume = counted * static_cast<double>(levels) * m.cell_volume;
  g.volume_m3 = volume < m.min_volume ? 0.0 : volume;
  return g;
}

std::int64_t GraphGain::cellSizeMm() const { return impl_->cell; }

bool GraphGain::hullIsSimple() const { return impl_->polygon.simple(); }

}  // namespace gg::gain
