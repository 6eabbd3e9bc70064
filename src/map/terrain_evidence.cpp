#include "gg/map/terrain_evidence.h"

#include <algorithm>
#include <cmath>

#include "gg/common/error.h"

namespace gg::map {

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

TerrainEvidence::Tile& TerrainEvidence::tile(std::int64_t tx, std::int64_t ty) {
  if (last_ != nullptr && tx == last_tx_ && ty == last_ty_) return *last_;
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
    ++tiles_;
  }
  last_ = slot.get();
  last_tx_ = tx;
  last_ty_ = ty;
  return *slot;
}

TerrainEvidence::Cell& TerrainEvidence::cell(std::int64_t ix, std::int64_t iy, Tile*& out) {
  const std::int64_t tx = tileOf(ix), ty = tileOf(iy);
  out = &tile(tx, ty);
  return out->cells[static_cast<std::size_t>((ix - tx * kTile) * kTile + (iy - ty * kTile))];
}

TerrainEvidence::Cell TerrainEvidence::at(std::int64_t ix, std::int64_t iy) const {
  const std::int64_t tx = tileOf(ix), ty = tileOf(iy);
  const Tile* t = findTile(tx, ty);
  if (t == nullptr) return Cell{};
  return t->cells[static_cast<std::size_t>((ix - tx * kTile) * kTile + (iy - ty * kTile))];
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

void TerrainEvidence::noteHit(std::int64_t ix, std::int64_t iy, double z, double tol,
                              std::vector<Index>& out) {
  Tile* tile = nullptr;
  Cell& c = cell(ix, iy, tile);
  const float zf = static_cast<float>(z);
  if (zf >= c.hit_min) return;
  if (!(zf >= c.hit_min - tol)) out.push_back({ix, iy});
  c.hit_min = zf;
}

void TerrainEvidence::insertRay(const Vec3& origin, const Vec3& end, bool hit,
                                double change_tolerance, std::vector<Index>& changed) {
  if (!origin.allFinite() || !end.allFinite() || end.z() >= origin.z()) return;
  // A 2-D voxel walk (Amanatides and Woo) over the cells under the ray; the ray's height falls
  // linearly with the parameter t, so its lowest point over a cell is where it leaves the cell.
  // The walk keeps its tile and the cell's place in it, so a step is a few additions (this runs
  // for every cell under every descending ray of every scan).
  std::int64_t ix = index(origin.x()), iy = index(origin.y());
  const std::int64_t ex = index(end.x()), ey = index(end.y());
  const Vec3 d = end - origin;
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
    t = &tile(tx, ty);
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
  if (hit) {
    noteHit(ex, ey, end.z(), change_tolerance, changed);
  } else {
    pass(end.z());
  }
}

}  // namespace gg::map
