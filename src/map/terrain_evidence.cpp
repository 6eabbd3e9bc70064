#include "gg/map/terrain_evidence.h"

#include <algorithm>
#include <cmath>

#include "gg/common/error.h"

namespace gg::map {
namespace {

// Adds a tile's `bins` (bit k: bin bin0 + k) to `out`, shifted to out.bin0 (the first tile's,
// while `first`); bins beyond those of `out` are dropped.
void mergeBins(TerrainEvidence::DiscReturns& out, bool& first, std::uint64_t bins,
               std::int64_t bin0) {
  if (first) {
    out.bin0 = bin0;
    first = false;
  }
  const std::int64_t shift = bin0 - out.bin0;
  if (shift == 0) {
    out.bins |= bins;
  } else if (shift > 0 && shift < TerrainEvidence::kBins) {
    out.bins |= bins << shift;
  } else if (shift < 0 && shift > -TerrainEvidence::kBins) {
    out.bins |= bins >> -shift;
  }
}

}  // namespace

TerrainEvidence::TerrainEvidence(double resolution) : resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw ConfigError("terrain evidence: resolution must be positive and finite");
  }
}

std::int64_t TerrainEvidence::index(double v) const {
  return static_cast<std::int64_t>(std::floor(v / resolution_));
}

std::int64_t TerrainEvidence::tileOf(std::int64_t i) {
  // Floor division (an arithmetic shift: kTile is 16), so that negative cells fall in the tile
  // below zero.
  static_assert(kTile == 16, "tileOf shifts by 4");
  return i >> 4;
}

const TerrainEvidence::Tile* TerrainEvidence::findTile(std::int64_t tx, std::int64_t ty) const {
  const std::int64_t i = tx - tx0_, j = ty - ty0_;
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return nullptr;
  return table_[static_cast<std::size_t>(i * ny_ + j)].get();
}

TerrainEvidence::Tile& TerrainEvidence::tile(std::int64_t tx, std::int64_t ty, double sensor_z,
                                             std::vector<Index>& changed) {
  const auto rebase = [&](Tile& t) -> Tile& {
    if (std::abs(sensor_z - t.base_z) <= kRebase) return t;
    t.cells.fill(Cell{});
    t.pass_min = std::numeric_limits<float>::infinity();
    t.bin0 = static_cast<std::int64_t>(std::floor(sensor_z / kBin)) - kBinsBelowSensor;
    t.base_z = sensor_z;
    for (std::int64_t a = 0; a < kTile; ++a) {
      for (std::int64_t b = 0; b < kTile; ++b) changed.push_back({tx * kTile + a, ty * kTile + b});
    }
    return t;
  };
  if (last_ != nullptr && tx == last_tx_ && ty == last_ty_) return rebase(*last_);
  std::int64_t i = tx - tx0_, j = ty - ty0_;
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) {
    // Grown to the union with some slack each side, so that a robot driving on seldom grows it.
    constexpr std::int64_t kSlack = 8;
    const std::int64_t x0 = nx_ == 0 ? tx - kSlack : std::min(tx0_, tx - kSlack);
    const std::int64_t y0 = ny_ == 0 ? ty - kSlack : std::min(ty0_, ty - kSlack);
    const std::int64_t x1 = nx_ == 0 ? tx + kSlack : std::max(tx0_ + nx_ - 1, tx + kSlack);
    const std::int64_t y1 = ny_ == 0 ? ty + kSlack : std::max(ty0_ + ny_ - 1, ty + kSlack);
    std::vector<std::unique_ptr<Tile>> grown(
        static_cast<std::size_t>((x1 - x0 + 1) * (y1 - y0 + 1)));
    for (std::int64_t a = 0; a < nx_; ++a) {
      for (std::int64_t b = 0; b < ny_; ++b) {
        grown[static_cast<std::size_t>((a + tx0_ - x0) * (y1 - y0 + 1) + (b + ty0_ - y0))] =
            std::move(table_[static_cast<std::size_t>(a * ny_ + b)]);
      }
    }
    table_ = std::move(grown);
    tx0_ = x0;
    ty0_ = y0;
    nx_ = x1 - x0 + 1;
    ny_ = y1 - y0 + 1;
    i = tx - tx0_;
    j = ty - ty0_;
  }
  std::unique_ptr<Tile>& slot = table_[static_cast<std::size_t>(i * ny_ + j)];
  if (!slot) {
    slot = std::make_unique<Tile>();
    slot->bin0 = static_cast<std::int64_t>(std::floor(sensor_z / kBin)) - kBinsBelowSensor;
    slot->base_z = sensor_z;
    ++tiles_;
  }
  last_ = slot.get();
  last_tx_ = tx;
  last_ty_ = ty;
  return rebase(*slot);
}

TerrainEvidence::Cell TerrainEvidence::at(std::int64_t ix, std::int64_t iy) const {
  const std::int64_t tx = tileOf(ix), ty = tileOf(iy);
  const Tile* t = findTile(tx, ty);
  if (t == nullptr) return Cell{};
  return t->cells[static_cast<std::size_t>((ix - tx * kTile) * kTile + (iy - ty * kTile))];
}

double TerrainEvidence::binBottom(std::int64_t ix, std::int64_t iy, int k) const {
  const Tile* t = findTile(tileOf(ix), tileOf(iy));
  if (t == nullptr) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(t->bin0 + k) * kBin;
}

bool TerrainEvidence::DiscReturns::inBand(double z0, double z1) const {
  // The bits of the bins wholly within [z0, z1]; the epsilon keeps a bound on a bin's face
  // inclusive.
  constexpr double kEps = 1e-9;
  const double lo = std::max(std::ceil(z0 / kBin - kEps) - static_cast<double>(bin0), 0.0);
  const double hi =
      std::min(std::floor(z1 / kBin + kEps) - 1.0 - static_cast<double>(bin0), kBins - 1.0);
  if (!(lo <= hi)) return false;  // also NaN bounds
  const int k0 = static_cast<int>(lo), k1 = static_cast<int>(hi);
  const std::uint64_t upto =
      k1 == kBins - 1 ? ~std::uint64_t{0} : (std::uint64_t{1} << (k1 + 1)) - 1;
  return (bins & upto & ~((std::uint64_t{1} << k0) - 1)) != 0;
}

template <typename Visit>
void TerrainEvidence::gather(std::int64_t ix0, std::int64_t ix1, std::int64_t iy0, std::int64_t iy1,
                             DiscReturns& out, Visit&& visit) const {
  bool first = true;
  for (std::int64_t tx = tileOf(ix0); tx <= tileOf(ix1); ++tx) {
    for (std::int64_t ty = tileOf(iy0); ty <= tileOf(iy1); ++ty) {
      const Tile* t = findTile(tx, ty);
      if (t == nullptr) continue;
      std::uint64_t bins = 0;
      const std::int64_t ax = std::max(ix0, tx * kTile), bx = std::min(ix1, tx * kTile + kTile - 1);
      const std::int64_t ay = std::max(iy0, ty * kTile), by = std::min(iy1, ty * kTile + kTile - 1);
      for (std::int64_t ix = ax; ix <= bx; ++ix) {
        const Cell* row = &t->cells[static_cast<std::size_t>((ix - tx * kTile) * kTile)];
        for (std::int64_t iy = ay; iy <= by; ++iy) visit(ix, iy, row[iy - ty * kTile], bins);
      }
      mergeBins(out, first, bins, t->bin0);
    }
  }
}

TerrainEvidence::DiscReturns TerrainEvidence::returnsUnder(const Vec2& c, double radius, double lo,
                                                           double hi) const {
  DiscReturns out;
  const std::int64_t ix0 = index(c.x() - radius), ix1 = index(c.x() + radius);
  const std::int64_t iy0 = index(c.y() - radius), iy1 = index(c.y() + radius);
  const double r2 = radius * radius, overlap2 = r2 - 1e-9;
  const double half = 0.5 * resolution_;
  // Per column of the box: the squared distances from the centre to the cells' centres and to
  // their nearest points across y, which every row reuses (one pair of buffers per thread, grown
  // once: no allocation per query).
  thread_local std::vector<double> centre_y2, near_y2;
  const auto span_y = static_cast<std::size_t>(iy1 - iy0 + 1);
  centre_y2.resize(span_y);
  near_y2.resize(span_y);
  for (std::size_t j = 0; j < span_y; ++j) {
    const double cy = centre(iy0 + static_cast<std::int64_t>(j)) - c.y();
    const double ey = std::max(std::abs(cy) - half, 0.0);
    centre_y2[j] = cy * cy;
    near_y2[j] = ey * ey;
  }
  std::int64_t row_x = std::numeric_limits<std::int64_t>::min();
  double centre_x2 = 0.0, near_x2 = 0.0;
  gather(ix0, ix1, iy0, iy1, out,
         [&](std::int64_t ix, std::int64_t iy, const Cell& cell, std::uint64_t& bins) {
           if (ix != row_x) {
             const double cx = centre(ix) - c.x();
             const double ex = std::max(std::abs(cx) - half, 0.0);
             centre_x2 = cx * cx;
             near_x2 = ex * ex;
             row_x = ix;
           }
           const auto j = static_cast<std::size_t>(iy - iy0);
           // The square overlaps the disc (strictly: touching a face is no overlap).
           if (near_x2 + near_y2[j] < overlap2) bins |= cell.hit_bins;
           if (centre_x2 + centre_y2[j] <= r2 && cell.hit_min >= lo && cell.hit_min <= hi) {
             out.floor_min = std::min(out.floor_min, cell.hit_min);
             ++out.floor_count;
           }
         });
  return out;
}

TerrainEvidence::DiscReturns TerrainEvidence::returnsAlong(const Vec2& a, const Vec2& b,
                                                           double radius, double lo,
                                                           double hi) const {
  DiscReturns out;
  bool first = true;
  const Vec2 d = b - a;
  // A cell's square meets a disc centred on the segment only if the cell's centre lies within
  // the radius plus half the cell's diagonal of the segment. Per row of cells (x = const), the
  // centres within that reach lie within `reach` in y of the segment's points within `reach` in
  // x: a span, so each cell is visited once and tested with nothing but its contents.
  const double reach = radius + 0.5 * std::sqrt(2.0) * resolution_ + 1e-9;
  const std::int64_t ix0 = index(std::min(a.x(), b.x()) - reach);
  const std::int64_t ix1 = index(std::max(a.x(), b.x()) + reach);
  for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
    const double cx = centre(ix);
    double t0 = 0.0, t1 = 1.0;
    if (d.x() != 0.0) {
      t0 = std::max(0.0, std::min((cx - reach - a.x()) / d.x(), (cx + reach - a.x()) / d.x()));
      t1 = std::min(1.0, std::max((cx - reach - a.x()) / d.x(), (cx + reach - a.x()) / d.x()));
      if (t0 > t1) continue;
    } else if (std::abs(cx - a.x()) > reach) {
      continue;
    }
    const double y0 = a.y() + t0 * d.y(), y1 = a.y() + t1 * d.y();
    const std::int64_t iy0 = index(std::min(y0, y1) - reach);
    const std::int64_t iy1 = index(std::max(y0, y1) + reach);
    const std::int64_t tx = tileOf(ix);
    for (std::int64_t ty = tileOf(iy0); ty <= tileOf(iy1); ++ty) {
      const Tile* t = findTile(tx, ty);
      if (t == nullptr) continue;
      const Cell* row = &t->cells[static_cast<std::size_t>((ix - tx * kTile) * kTile)];
      const std::int64_t ay = std::max(iy0, ty * kTile) - ty * kTile;
      const std::int64_t by = std::min(iy1, ty * kTile + kTile - 1) - ty * kTile;
      std::uint64_t bins = 0;
      for (std::int64_t j = ay; j <= by; ++j) {
        const Cell& cell = row[j];
        bins |= cell.hit_bins;
        // Floor returns from every cell visited, not only those within `radius`: a lower
        // lowest floor only widens the band the caller tests.
        if (cell.hit_min >= lo && cell.hit_min <= hi) {
          out.floor_min = std::min(out.floor_min, cell.hit_min);
          ++out.floor_count;
        }
      }
      mergeBins(out, first, bins, t->bin0);
    }
  }
  return out;
}

float TerrainEvidence::lowestPass(const Vec2& lo, const Vec2& hi) const {
  float out = std::numeric_limits<float>::infinity();
  const std::int64_t tx0 = tileOf(index(lo.x())), tx1 = tileOf(index(hi.x()));
  const std::int64_t ty0 = tileOf(index(lo.y())), ty1 = tileOf(index(hi.y()));
  for (std::int64_t tx = tx0; tx <= tx1; ++tx) {
    for (std::int64_t ty = ty0; ty <= ty1; ++ty) {
      const Tile* t = findTile(tx, ty);
      if (t != nullptr) out = std::min(out, t->pass_min);
    }
  }
  return out;
}

void TerrainEvidence::insertPass(std::int64_t ix, std::int64_t iy, double z, double sensor_z,
                                 std::vector<Index>& changed) {
  if (!std::isfinite(z) || !std::isfinite(sensor_z)) return;
  const std::int64_t tx = tileOf(ix), ty = tileOf(iy);
  Tile& t = tile(tx, ty, sensor_z, changed);
  Cell& c = t.cells[static_cast<std::size_t>((ix - tx * kTile) * kTile + (iy - ty * kTile))];
  const float zf = static_cast<float>(z);
  if (!(zf < c.pass_min)) return;
  c.pass_min = zf;
  t.pass_min = std::min(t.pass_min, zf);
  changed.push_back({ix, iy});
}

void TerrainEvidence::insertRay(const Vec3& origin, const Vec3& end, bool hit,
                                double change_tolerance, std::vector<Index>& changed) {
  if (!origin.allFinite() || !end.allFinite() || end.z() >= origin.z()) return;
  // A 2-D voxel walk (Amanatides and Woo) over the cells under the ray; the ray's height falls
  // linearly with the parameter t, so its lowest point over a cell is where it leaves the cell.
  // The walk keeps its tile and the cell's place in it, so a step is a few additions (this runs
  // for every cell under every descending ray of every scan).
  const Vec3 d = end - origin;
  std::int64_t ix = index(origin.x()), iy = index(origin.y());
  // A return lies on the surface the ray met, and the matter lies beyond it along the ray: a hit
  // on a cell face (every face of a voxelised world) belongs to the cell behind the face, not to
  // the free cell in front of it that float rounding may pick. A millionth of a cell decides it.
  const double run = d.head<2>().norm();
  const Vec2 end_cell = hit && run > 0.0
                            ? Vec2(end.head<2>() + d.head<2>() * (1e-6 * resolution_ / run))
                            : Vec2(end.head<2>());
  const std::int64_t ex = index(end_cell.x()), ey = index(end_cell.y());
  const auto setup = [&](double o, double dv, std::int64_t i, int& step, double& t_max,
                         double& t_delta) {
    if (dv > 0.0) {
      step = 1;
      t_max = ((static_cast<double>(i) + 1.0) * resolution_ - o) / dv;
      t_delta = resolution_ / dv;
    } else if (dv < 0.0) {
      step = -1;
      t_max = (static_cast<double>(i) * resolution_ - o) / dv;
      t_delta = -resolution_ / dv;
    } else {
      step = 0;
      t_max = t_delta = std::numeric_limits<double>::infinity();
    }
  };
  int sx = 0, sy = 0;
  double tmx = 0.0, tmy = 0.0, tdx = 0.0, tdy = 0.0;
  setup(origin.x(), d.x(), ix, sx, tmx, tdx);
  setup(origin.y(), d.y(), iy, sy, tmy, tdy);
  const float tol = static_cast<float>(change_tolerance);
  Tile* t = nullptr;
  std::int64_t lx = 0, ly = 0;  // the cell's place in tile t
  const auto enter = [&] {
    const std::int64_t tx = tileOf(ix), ty = tileOf(iy);
    t = &tile(tx, ty, origin.z(), changed);
    lx = ix - tx * kTile;
    ly = iy - ty * kTile;
  };
  const auto pass = [&](double z) {
    Cell& c = t->cells[static_cast<std::size_t>(lx * kTile + ly)];
    const float zf = static_cast<float>(z);
    if (!(zf < c.pass_min)) return;
    if (!(zf >= c.pass_min - tol)) changed.push_back({ix, iy});
    c.pass_min = zf;
    t->pass_min = std::min(t->pass_min, zf);
  };
  enter();
  // Bounded by the cells between the ends, so float rounding at a corner cannot run away.
  const std::int64_t max_steps = std::abs(ex - ix) + std::abs(ey - iy);
  for (std::int64_t n = 0; n < max_steps && !(ix == ex && iy == ey); ++n) {
    pass(origin.z() + std::min({tmx, tmy, 1.0}) * d.z());
    if (tmx < tmy) {
      ix += sx;
      lx += sx;
      tmx += tdx;
    } else {
      iy += sy;
      ly += sy;
      tmy += tdy;
    }
    if (lx < 0 || ly < 0 || lx >= kTile || ly >= kTile) enter();
  }
  // The end's own cell: a return holds a surface there, so the ray's descent to it says nothing
  // about the cell's floor beyond the return; a miss passed over it.
  if (ix != ex || iy != ey) {
    ix = ex;
    iy = ey;
    enter();
  }
  if (!hit) {
    pass(end.z());
    return;
  }
  Cell& c = t->cells[static_cast<std::size_t>(lx * kTile + ly)];
  const float zf = static_cast<float>(end.z());
  bool noted = false;
  if (zf < c.hit_min) {
    noted = !(zf >= c.hit_min - tol);
    c.hit_min = zf;
  }
  const std::int64_t k = static_cast<std::int64_t>(std::floor(end.z() / kBin)) - t->bin0;
  if (k >= 0 && k < kBins) {
    const std::uint64_t bit = std::uint64_t{1} << k;
    noted = noted || (c.hit_bins & bit) == 0;
    c.hit_bins |= bit;
  }
  if (noted) changed.push_back({ex, ey});
}

}  // namespace gg::map
