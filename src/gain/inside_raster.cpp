#include "inside_raster.h"

#include <algorithm>

#include "exact_geometry.h"

namespace gg::gain::detail {

bool InsideRaster::build(const LatticePolygon& polygon, std::int64_t cell, std::int64_t kx0,
                         std::int64_t kx1, std::int64_t ky0, std::int64_t ky1,
                         std::int64_t max_cells, const std::vector<std::uint8_t>* mask) {
  valid_ = false;
  width_ = height_ = 0;
  const std::int64_t h = cell / 2;
  std::int64_t x1 = kx1, y1 = ky1;
  if (mask != nullptr) {
    // Masked cells may lie anywhere in the block, so the raster covers all of it.
    x0_ = kx0;
    y0_ = ky0;
    if (x1 < x0_ || y1 < y0_) {
      valid_ = true;
      return true;
    }
  } else {
    if (polygon.edges().empty()) {
      valid_ = true;  // no interior and no edge: every cell is outside
      return true;
    }
    // Only cells whose centre lies in the polygon's bounding box can be inside or on it.
    x0_ = std::max(kx0, ceilDiv(polygon.minX() - h, cell));
    y0_ = std::max(ky0, ceilDiv(polygon.minY() - h, cell));
    x1 = std::min(kx1, floorDiv(polygon.maxX() - h, cell));
    y1 = std::min(ky1, floorDiv(polygon.maxY() - h, cell));
    if (x1 < x0_ || y1 < y0_) {
      valid_ = true;
      return true;
    }
  }
  if ((x1 - x0_ + 1) > max_cells / (y1 - y0_ + 1)) return false;
  width_ = x1 - x0_ + 1;
  height_ = y1 - y0_ + 1;
  const std::size_t stride = static_cast<std::size_t>(width_ + 1);
  cells_.assign(static_cast<std::size_t>(width_ * height_), kOut);
  toggles_.assign(stride * static_cast<std::size_t>(height_), 0);

  for (const LatticeEdge& e : polygon.edges()) {
    if (e.a.y == e.b.y) continue;  // PNPOLY never counts a horizontal edge
    const LatticePoint& lo = e.a.y < e.b.y ? e.a : e.b;
    const LatticePoint& hi = e.a.y < e.b.y ? e.b : e.a;
    // Rows whose centre y satisfies lo.y <= y < hi.y, i.e. (a.y > y) != (b.y > y).
    const std::int64_t j0 = std::max(y0_, ceilDiv(lo.y - h, cell));
    const std::int64_t j1 = std::min(y1, ceilDiv(hi.y - h, cell) - 1);
    const Int128 d = hi.y - lo.y;
    for (std::int64_t j = j0; j <= j1; ++j) {
      const std::int64_t y = j * cell + h;
      // Cell k is counted when its centre is strictly left of the crossing: x * d < n.
      const Int128 n =
          static_cast<Int128>(lo.x) * d + static_cast<Int128>(hi.x - lo.x) * (y - lo.y);
      const Int128 kmax = floorDiv128(n - h * d - 1, cell * d);
      const Int128 idx = std::clamp<Int128>(kmax + 1 - x0_, 0, width_);
      toggles_[static_cast<std::size_t>(j - y0_) * stride + static_cast<std::size_t>(idx)] ^= 1;
    }
  }
  for (std::int64_t j = 0; j < height_; ++j) {
    const std::uint8_t* t = &toggles_[static_cast<std::size_t>(j) * stride];
    std::uint8_t* row = &cells_[static_cast<std::size_t>(j * width_)];
    std::uint8_t parity = 0;
    for (std::int64_t i = width_ - 1; i >= 0; --i) {
      parity ^= t[i + 1];
      row[i] = parity;
    }
  }
  // Boundary: the cell centres lying exactly on an edge override the parity.
  for (const LatticeEdge& e : polygon.edges()) {
    const std::int64_t j0 = std::max(y0_, ceilDiv(e.y0 - h, cell));
    const std::int64_t j1 = std::min(y1, floorDiv(e.y1 - h, cell));
    for (std::int64_t j = j0; j <= j1; ++j) {
      const std::int64_t y = j * cell + h;
      std::uint8_t* row = &cells_[static_cast<std::size_t>((j - y0_) * width_)];
      if (e.a.y == e.b.y) {
        const std::int64_t k0 = std::max(x0_, ceilDiv(e.x0 - h, cell));
        const std::int64_t k1 = std::min(x1, floorDiv(e.x1 - h, cell));
        for (std::int64_t k = k0; k <= k1; ++k) row[k - x0_] = kEdge;
        continue;
      }
      const LatticePoint& lo = e.a.y < e.b.y ? e.a : e.b;
      const LatticePoint& hi = e.a.y < e.b.y ? e.b : e.a;
      const Int128 d = hi.y - lo.y;
      const Int128 n =
          static_cast<Int128>(lo.x) * d + static_cast<Int128>(hi.x - lo.x) * (y - lo.y);
      const Int128 r = n - h * d;
      const Int128 q = cell * d;
      if (r % q != 0) continue;
      const Int128 k = r / q;
      if (k >= x0_ && k <= x1) row[static_cast<std::size_t>(k - x0_)] = kEdge;
    }
  }
  if (mask != nullptr) {
    const std::size_t block_width = static_cast<std::size_t>(kx1 - kx0 + 1);
    for (std::int64_t j = 0; j < height_; ++j) {
      std::uint8_t* row = &cells_[static_cast<std::size_t>(j * width_)];
      const std::uint8_t* m = &(*mask)[static_cast<std::size_t>(j) * block_width];
      for (std::int64_t i = 0; i < width_; ++i) {
        if (row[i] == kOut && m[i] != 0) row[i] = kMasked;
      }
    }
  }
  outside_before_.assign(static_cast<std::size_t>(height_) * stride, 0);
  for (std::int64_t j = 0; j < height_; ++j) {
    const std::uint8_t* row = &cells_[static_cast<std::size_t>(j * width_)];
    std::int32_t* p = &outside_before_[static_cast<std::size_t>(j) * stride];
    for (std::int64_t i = 0; i < width_; ++i) p[i + 1] = p[i] + (row[i] == kOut ? 1 : 0);
  }
  valid_ = true;
  return true;
}

}  // namespace gg::gain::detail
