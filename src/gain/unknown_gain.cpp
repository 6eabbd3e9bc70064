#include "gg/gain/unknown_gain.h"

#include <algorithm>
#include <cmath>

#include "gg/gain/lattice.h"
#include "gg/gain/slab.h"
#include "gg/map/ray_keys.h"

namespace gg::gain {
namespace {

// OctoMap keys are index + 2^15 (octomap's tree_max_val at the default depth of 16).
constexpr std::int64_t kKeyOffset = 32768;

}  // namespace

UnknownGain::UnknownGain(const map::OccupancyMap& map, const GainConfig& config)
    : map_(map), config_(config) {
  config_.validate();
}

void UnknownGain::prepare(const GainContext& context) { window_ = context.window; }

CellState UnknownGain::stateAt(const octomap::OcTreeKey& key) const {
  const std::int64_t x = static_cast<std::int64_t>(key[0]) - kKeyOffset - box_.x0;
  const std::int64_t y = static_cast<std::int64_t>(key[1]) - kKeyOffset - box_.y0;
  const std::int64_t z = static_cast<std::int64_t>(key[2]) - kKeyOffset - box_.z0;
  if (x >= 0 && y >= 0 && z >= 0 && x < box_.nx && y < box_.ny && z < box_.nz) {
    return static_cast<CellState>(
        states_[static_cast<std::size_t>((z * box_.ny + y) * box_.nx + x)]);
  }
  return map_.cellState(key);
}

void UnknownGain::fillStates(const Box& box) {
  box_ = box;
  states_.assign(static_cast<std::size_t>(box.nx * box.ny * box.nz),
                 static_cast<std::uint8_t>(CellState::kUnknown));
  const octomap::OcTree& tree = *map_.octree();
  const auto key = [](std::int64_t i) { return static_cast<octomap::key_type>(i + kKeyOffset); };
  const octomap::OcTreeKey lo(key(box.x0), key(box.y0), key(box.z0));
  const octomap::OcTreeKey hi(key(box.x0 + box.nx - 1), key(box.y0 + box.ny - 1),
                              key(box.z0 + box.nz - 1));
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    // A pruned leaf covers 2^level keys per axis from its index key; clip it to the box.
    const unsigned level = depth - it.getDepth();
    const octomap::OcTreeKey k = it.getIndexKey();
    const std::int64_t n = std::int64_t{1} << level;
    const auto value = static_cast<std::uint8_t>(tree.isNodeOccupied(*it) ? CellState::kOccupied
                                                                          : CellState::kFree);
    const auto clip = [n](std::int64_t first, std::int64_t b0, std::int64_t bn, std::int64_t* a,
                          std::int64_t* b) {
      *a = std::max(first, b0) - b0;
      *b = std::min(first + n, b0 + bn) - b0;
    };
    std::int64_t xa, xb, ya, yb, za, zb;
    clip(static_cast<std::int64_t>(k[0]) - kKeyOffset, box.x0, box.nx, &xa, &xb);
    clip(static_cast<std::int64_t>(k[1]) - kKeyOffset, box.y0, box.ny, &ya, &yb);
    clip(static_cast<std::int64_t>(k[2]) - kKeyOffset, box.z0, box.nz, &za, &zb);
    for (std::int64_t z = za; z < zb; ++z) {
      for (std::int64_t y = ya; y < yb; ++y) {
        std::uint8_t* row = &states_[static_cast<std::size_t>((z * box.ny + y) * box.nx)];
        std::fill(row + xa, row + xb, value);
      }
    }
  }
}

GainValue UnknownGain::evaluate(const Vec3& v) {
  GainValue g;
  if (!v.allFinite() || !isLatticeRepresentable(v.head<2>())) return g;
  const double res = map_.resolution();
  const double range = config_.range_m;
  // Candidate key indices: centres within range in x and y, and within the window [min, max).
  std::int64_t ix0 = static_cast<std::int64_t>(std::ceil((v.x() - range) / res - 0.5));
  std::int64_t ix1 = static_cast<std::int64_t>(std::floor((v.x() + range) / res - 0.5));
  std::int64_t iy0 = static_cast<std::int64_t>(std::ceil((v.y() - range) / res - 0.5));
  std::int64_t iy1 = static_cast<std::int64_t>(std::floor((v.y() + range) / res - 0.5));
  if (window_) {
    ix0 = std::max(ix0, static_cast<std::int64_t>(std::ceil(window_->min.x() / res - 0.5)));
    ix1 = std::min(ix1, static_cast<std::int64_t>(std::ceil(window_->max.x() / res - 0.5)) - 1);
    iy0 = std::max(iy0, static_cast<std::int64_t>(std::ceil(window_->min.y() / res - 0.5)));
    iy1 = std::min(iy1, static_cast<std::int64_t>(std::ceil(window_->max.y() / res - 0.5)) - 1);
  }
  const LevelRange levels =
      slabLevels(v.z(), res, config_.slab_below_m, config_.slab_above_m, window_);
  // The addressable key range of the octree is [-2^15, 2^15).
  ix0 = std::max(ix0, -kKeyOffset);
  iy0 = std::max(iy0, -kKeyOffset);
  ix1 = std::min(ix1, kKeyOffset - 1);
  iy1 = std::min(iy1, kKeyOffset - 1);
  const std::int64_t iz0 = std::max(levels.first, -kKeyOffset);
  const std::int64_t iz1 = std::min(levels.last, kKeyOffset - 1);
  if (ix1 < ix0 || iy1 < iy0 || iz1 < iz0) return g;
  octomap::OcTreeKey vkey;
  const octomap::OcTree& tree = *map_.octree();
  if (!tree.coordToKeyChecked(v.x(), v.y(), v.z(), vkey)) return g;
  // Every ray stays in the box spanned by the candidates and the viewpoint's voxel.
  const std::int64_t vx = static_cast<std::int64_t>(vkey[0]) - kKeyOffset;
  const std::int64_t vy = static_cast<std::int64_t>(vkey[1]) - kKeyOffset;
  const std::int64_t vz = static_cast<std::int64_t>(vkey[2]) - kKeyOffset;
  Box box;
  box.x0 = std::min(ix0, vx);
  box.y0 = std::min(iy0, vy);
  box.z0 = std::min(iz0, vz);
  box.nx = std::max(ix1, vx) - box.x0 + 1;
  box.ny = std::max(iy1, vy) - box.y0 + 1;
  box.nz = std::max(iz1, vz) - box.z0 + 1;
  fillStates(box);

  const double r2 = range * range;
  const double tan_half = std::tan(0.5 * config_.vertical_fov_deg * M_PI / 180.0);
  const octomap::point3d origin(static_cast<float>(v.x()), static_cast<float>(v.y()),
                                static_cast<float>(v.z()));
  std::int64_t count = 0;
  for (std::int64_t iz = iz0; iz <= iz1; ++iz) {
    const double cz = (static_cast<double>(iz) + 0.5) * res;
    const double dz = cz - v.z();
    for (std::int64_t iy = iy0; iy <= iy1; ++iy) {
      const double cy = (static_cast<double>(iy) + 0.5) * res;
      const double dy = cy - v.y();
      const std::uint8_t* row =
          &states_[static_cast<std::size_t>(((iz - box.z0) * box.ny + (iy - box.y0)) * box.nx)];
      for (std::int64_t ix = ix0; ix <= ix1; ++ix) {
        const double cx = (static_cast<double>(ix) + 0.5) * res;
        const double dx = cx - v.x();
        const double rho2 = dx * dx + dy * dy;
        if (rho2 + dz * dz > r2) continue;
        // Status first: only unknown voxels need a ray.
        if (row[ix - box.x0] != static_cast<std::uint8_t>(CellState::kUnknown)) continue;
        const double cone = std::sqrt(rho2) * tan_half;
        const bool in_fov = config_.reproduce_dsvp_fov_bug ? dz < cone : std::abs(dz) < cone;
        if (!in_fov) continue;
        const octomap::OcTreeKey target(static_cast<octomap::key_type>(ix + kKeyOffset),
                                        static_cast<octomap::key_type>(iy + kKeyOffset),
                                        static_cast<octomap::key_type>(iz + kKeyOffset));
        const octomap::point3d end(static_cast<float>(cx), static_cast<float>(cy),
                                   static_cast<float>(cz));
        // The ray's keys as computeRayKeys gives them, walked until the first occupied one.
        const map::RayWalk walk =
            map::walkRayKeys(tree, origin, end, [&](unsigned x, unsigned y, unsigned z) {
              const octomap::OcTreeKey k(static_cast<octomap::key_type>(x),
                                         static_cast<octomap::key_type>(y),
                                         static_cast<octomap::key_type>(z));
              return k == target || stateAt(k) != CellState::kOccupied;
            });
        if (walk == map::RayWalk::kOutOfRange) {
          tree.computeRayKeys(origin, end, ray_);  // OctoMap's warning, as before
          continue;
        }
        if (walk == map::RayWalk::kEnded) ++count;
      }
    }
  }
  g.cells = count;
  g.volume_m3 = static_cast<double>(count) < config_.min_effective_gain
                    ? 0.0
                    : static_cast<double>(count) * res * res * res;
  return g;
}

}  // namespace gg::gain
