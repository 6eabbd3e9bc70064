#include "gg/world/world_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace gg::world {
namespace {

constexpr double kEps = 1e-9;

// An oriented rectangle in the xy plane: centre, unit axis along its length, half extents.
struct Rect2 {
  Vec2 center;
  Vec2 axis;
  double half_length;
  double half_width;
};

Rect2 segmentRect(const Vec2& from, const Vec2& to, double width, double end_extension) {
  const Vec2 d = to - from;
  const double len = d.norm();
  const Vec2 u = len > kEps ? Vec2(d / len) : Vec2(1.0, 0.0);
  return {0.5 * (from + to), u, 0.5 * len + end_extension, 0.5 * width};
}

// Open-set overlap of an axis-aligned square cell and an oriented rectangle (separating axes:
// the two cell axes and the two rectangle axes).
bool overlaps(const Rect2& r, const Vec2& cell_center, double cell_half) {
  const Vec2 n(-r.axis.y(), r.axis.x());
  const Vec2 d = cell_center - r.center;
  for (int a = 0; a < 2; ++a) {
    const double ext = std::abs(r.axis[a]) * r.half_length + std::abs(n[a]) * r.half_width;
    if (std::abs(d[a]) >= cell_half + ext - kEps) return false;
  }
  const double cell_ext_u = cell_half * (std::abs(r.axis.x()) + std::abs(r.axis.y()));
  const double cell_ext_n = cell_half * (std::abs(n.x()) + std::abs(n.y()));
  if (std::abs(d.dot(r.axis)) >= r.half_length + cell_ext_u - kEps) return false;
  if (std::abs(d.dot(n)) >= r.half_width + cell_ext_n - kEps) return false;
  return true;
}

bool overlapsDisc(const Vec2& center, double radius, const Vec2& cell_center, double cell_half) {
  const double dx = std::max(0.0, std::abs(cell_center.x() - center.x()) - cell_half);
  const double dy = std::max(0.0, std::abs(cell_center.y() - center.y()) - cell_half);
  return dx * dx + dy * dy < radius * radius - kEps;
}

class Rasterizer {
 public:
  explicit Rasterizer(DenseGrid& grid) : grid_(grid), half_(0.5 * grid.resolution()) {}

  // Calls f(local index, cell centre) for every cell whose xy box meets [lo, hi] and whose z
  // range overlaps the open interval (z0, z1).
  template <typename F>
  void forCells(const Vec2& lo, const Vec2& hi, double z0, double z1, F&& f) {
    const Index3 a = grid_.globalIndex(Vec3(lo.x(), lo.y(), z0)) - grid_.origin();
    const Index3 b = grid_.globalIndex(Vec3(hi.x(), hi.y(), z1)) - grid_.origin();
    const Index3& d = grid_.dims();
    for (int k = std::max(0, a.z()); k <= std::min(d.z() - 1, b.z()); ++k) {
      const Vec3 cmin = grid_.cellMin(Index3(0, 0, k));
      if (!(cmin.z() < z1 - kEps && z0 < cmin.z() + grid_.resolution() - kEps)) continue;
      for (int j = std::max(0, a.y()); j <= std::min(d.y() - 1, b.y()); ++j) {
        for (int i = std::max(0, a.x()); i <= std::min(d.x() - 1, b.x()); ++i) {
          const Index3 l(i, j, k);
          f(l, grid_.cellCenter(l));
        }
      }
    }
  }

  void fillRect(const Rect2& r, double z0, double z1, CellState s) {
    const double ex = std::abs(r.axis.x()) * r.half_length + std::abs(r.axis.y()) * r.half_width;
    const double ey = std::abs(r.axis.y()) * r.half_length + std::abs(r.axis.x()) * r.half_width;
    forCells(r.center - Vec2(ex, ey), r.center + Vec2(ex, ey), z0, z1,
             [&](const Index3& l, const Vec3& c) {
               if (overlaps(r, c.head<2>(), half_)) grid_.set(l, s);
             });
  }

  // A solid of revolution whose radius at height h above `base` is radius_at(h).
  template <typename R>
  void fillRound(const Vec2& center, double radius, double base, double height, R&& radius_at) {
    const Vec2 e = Vec2::Constant(radius);
    forCells(center - e, center + e, base, base + height, [&](const Index3& l, const Vec3& c) {
      // The widest part of a tapering solid within the cell is at the cell's lower face.
      const double h = std::max(0.0, c.z() - half_ - base);
      if (overlapsDisc(center, radius_at(h), c.head<2>(), half_))
        grid_.set(l, CellState::kOccupied);
    });
  }

  double half() const { return half_; }

 private:
  DenseGrid& grid_;
  double half_;
};

}  // namespace

GroundTruth buildWorld(const WorldSpec& spec) {
  spec.validate();
  DenseGrid grid(spec.resolution, spec.bounds.min, spec.bounds.max, CellState::kFree);
  Rasterizer r(grid);
  const double f = spec.floor_height;
  const Vec2 lo = spec.bounds.min.head<2>(), hi = spec.bounds.max.head<2>();
  const auto box2 = [](const Vec2& a, const Vec2& b) {
    return Rect2{0.5 * (a + b), Vec2(1, 0), 0.5 * (b.x() - a.x()), 0.5 * (b.y() - a.y())};
  };
  if (spec.has_floor) r.fillRect(box2(lo, hi), f - spec.floor_thickness, f, CellState::kOccupied);
  for (const DitchSpec& d : spec.ditches) {
    // The ditch removes the floor and lays a new bottom at the ditch depth.
    r.fillRect(box2(d.min, d.max), f - d.depth, f, CellState::kFree);
    r.fillRect(box2(d.min, d.max), f - d.depth - spec.floor_thickness, f - d.depth,
               CellState::kOccupied);
  }
  for (const SlabSpec& slab : spec.slabs) {
    r.fillRect(box2(slab.min, slab.max), slab.z - slab.thickness, slab.z, CellState::kOccupied);
    // An opening is a hole in this slab only: what lies above or below it is kept.
    for (const OpeningSpec& o : slab.openings) {
      r.fillRect(box2(o.min.cwiseMax(slab.min), o.max.cwiseMin(slab.max)), slab.z - slab.thickness,
                 slab.z, CellState::kFree);
    }
  }
  for (const StepSpec& s : spec.steps) {
    const double b = s.base.value_or(f);
    r.fillRect(box2(s.min, s.max), b, b + s.height, CellState::kOccupied);
  }
  for (const RampSpec& ramp : spec.ramps) {
    const Rect2 rect = segmentRect(ramp.from, ramp.to, ramp.width, 0.0);
    const double len = 2.0 * rect.half_length;
    const double b = ramp.base.value_or(f);
    const double below = ramp.thickness.value_or(0.0);
    r.forCells(rect.center - Vec2::Constant(rect.half_length + ramp.width),
               rect.center + Vec2::Constant(rect.half_length + ramp.width), b - below,
               b + ramp.rise, [&](const Index3& l, const Vec3& c) {
                 if (!overlaps(rect, c.head<2>(), r.half())) return;
                 const double t =
                     std::clamp((c.head<2>() - ramp.from).dot(rect.axis) / len, 0.0, 1.0);
                 // A cell is solid when its centre is under the ramp surface: every cell above the
                 // base for a wedge, those within the thickness for a sloped slab.
                 const double surface = b + t * ramp.rise;
                 if (c.z() < surface && (!ramp.thickness || c.z() >= surface - *ramp.thickness))
                   grid.set(l, CellState::kOccupied);
               });
  }
  for (const WallSpec& w : spec.walls) {
    const double f = w.base.value_or(spec.floor_height);
    const double len = (w.to - w.from).norm();
    const Vec2 u = (w.to - w.from) / len;
    // The wall is split at its door openings into solid pieces and lintels above the doors.
    std::vector<DoorSpec> doors = w.doors;
    std::sort(doors.begin(), doors.end(),
              [](const DoorSpec& a, const DoorSpec& b) { return a.at < b.at; });
    double t = -0.5 * w.thickness;
    for (const DoorSpec& d : doors) {
      const double d0 = d.at - 0.5 * d.width, d1 = d.at + 0.5 * d.width;
      if (d0 > t)
        r.fillRect(segmentRect(w.from + t * u, w.from + d0 * u, w.thickness, 0.0), f, f + w.height,
                   CellState::kOccupied);
      if (d.height < w.height) {
        r.fillRect(segmentRect(w.from + d0 * u, w.from + d1 * u, w.thickness, 0.0), f + d.height,
                   f + w.height, CellState::kOccupied);
      }
      t = std::max(t, d1);
    }
    const double end = len + 0.5 * w.thickness;
    if (end > t)
      r.fillRect(segmentRect(w.from + t * u, w.from + end * u, w.thickness, 0.0), f, f + w.height,
                 CellState::kOccupied);
  }
  for (const BoxSpec& b : spec.boxes) {
    r.fillRect(box2(b.min.head<2>(), b.max.head<2>()), b.min.z(), b.max.z(), CellState::kOccupied);
  }
  for (const CylinderSpec& c : spec.cylinders) {
    r.fillRound(c.center, c.radius, c.base.value_or(f), c.height, [&](double) { return c.radius; });
  }
  for (const RailingSpec& rail : spec.railings) {
    const double f = rail.base.value_or(spec.floor_height);
    const double len = (rail.to - rail.from).norm();
    const Vec2 u = (rail.to - rail.from) / len;
    const int gaps = std::max(1, static_cast<int>(std::ceil(len / rail.post_spacing - 1e-9)));
    for (int i = 0; i <= gaps; ++i) {
      const Vec2 p = rail.from + (len * i / gaps) * u;
      r.fillRect(Rect2{p, u, 0.5 * rail.post_size, 0.5 * rail.post_size}, f, f + rail.height,
                 CellState::kOccupied);
    }
    for (double h : rail.rails) {
      r.fillRect(segmentRect(rail.from, rail.to, rail.rail_thickness, 0.5 * rail.post_size),
                 f + h - 0.5 * rail.rail_thickness, f + h + 0.5 * rail.rail_thickness,
                 CellState::kOccupied);
    }
  }
  for (const ShrubSpec& s : spec.shrubs) {
    const double f = s.base.value_or(spec.floor_height);
    if (s.kind == ShrubSpec::Kind::kCone) {
      r.fillRound(s.center, s.radius, f, s.height,
                  [&](double h) { return s.radius * (1.0 - h / s.height); });
    } else {
      r.fillRound(s.center, s.radius, f, s.height, [&](double h) {
        const double q = std::min(1.0, h / s.height);
        return s.radius * std::sqrt(1.0 - q * q);
      });
    }
  }
  double start_rise = 0.0;
  if (!spec.terrain.flat()) {
    // Every column is raised by the terrain's height there, in whole cells: the floor and what
    // stands on it follow the ground.
    const TerrainHeight height(spec.terrain, lo, hi - lo);
    const double res = grid.resolution();
    const Index3& d = grid.dims();
    std::vector<std::uint8_t> column(static_cast<std::size_t>(d.z()));
    for (int j = 0; j < d.y(); ++j) {
      for (int i = 0; i < d.x(); ++i) {
        const Vec3 c = grid.cellCenter(Index3(i, j, 0));
        const int shift = static_cast<int>(std::lround(height(c.x(), c.y()) / res));
        if (shift == 0) continue;
        for (int k = 0; k < d.z(); ++k) column[k] = static_cast<std::uint8_t>(grid.at({i, j, k}));
        for (int k = 0; k < d.z(); ++k) {
          const int from = k - shift;
          grid.set({i, j, k}, from >= 0 && from < d.z() ? static_cast<CellState>(column[from])
                                                        : CellState::kFree);
        }
      }
    }
    const auto s = grid.localIndex(Vec3(spec.start.x, spec.start.y, f));
    if (s) {
      const Vec3 c = grid.cellCenter(*s);
      start_rise = std::lround(height(c.x(), c.y()) / res) * res;
    }
  }
  return GroundTruth(spec.name, std::move(grid), spec.start,
                     spec.start_probe_z.value_or(f + start_rise + 0.75));
}

}  // namespace gg::world
