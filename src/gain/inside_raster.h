// Inside/boundary/outside of every gain cell of one hull, computed once per hull (internal).
#ifndef GG_SRC_GAIN_INSIDE_RASTER_H_
#define GG_SRC_GAIN_INSIDE_RASTER_H_

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lattice_polygon.h"

namespace gg::gain::detail {

/// Cell states of the raster; kOut is 0 so that cells beyond the raster read as outside.
/// kMasked: an outside cell that a mask excludes from every count (a cell the map knows, when
/// known cells are worth nothing).
enum RasterCell : std::uint8_t { kOut = 0, kIn = 1, kEdge = 2, kMasked = 3 };

/// A scanline raster of LatticePolygon::side() over the cell centres (k * cell + cell / 2) of a
/// block of cells. It gives exactly the same answer as side() for every cell: the parity comes
/// from the same PNPOLY condition, decided with exact integer floor divisions per row, and the
/// boundary cells are the centres that lie exactly on an edge.
class InsideRaster {
 public:
  /// Rasterises `polygon` over the cells [kx0, kx1] x [ky0, ky1] clipped to its bounding box.
  /// Returns false (and stays invalid) when that block has more than `max_cells` cells.
  /// With a `mask` (row-major over the whole block, 1 = excluded) the raster covers the whole
  /// block, and the outside cells the mask excludes become kMasked: no count includes them.
  bool build(const LatticePolygon& polygon, std::int64_t cell, std::int64_t kx0, std::int64_t kx1,
             std::int64_t ky0, std::int64_t ky1, std::int64_t max_cells,
             const std::vector<std::uint8_t>* mask = nullptr);

  bool valid() const { return valid_; }
  /// Row ky of the block (cells x0() .. x0() + width() - 1), or nullptr outside the block.
  const std::uint8_t* row(std::int64_t ky) const {
    const std::int64_t y = ky - y0_;
    if (y < 0 || y >= height_) return nullptr;
    return &cells_[static_cast<std::size_t>(y * width_)];
  }
  std::int64_t x0() const { return x0_; }
  std::int64_t width() const { return width_; }
  /// Number of kOut cells among cells a..b of row ky (cells beyond the block are outside).
  std::int64_t outsideCount(std::int64_t ky, std::int64_t a, std::int64_t b) const {
    if (b < a) return 0;
    const std::int64_t y = ky - y0_;
    if (y < 0 || y >= height_ || b < x0_ || a >= x0_ + width_) return b - a + 1;
    const std::int64_t lo = std::max(a, x0_) - x0_;
    const std::int64_t hi = std::min(b, x0_ + width_ - 1) - x0_;
    const std::int32_t* p = &outside_before_[static_cast<std::size_t>(y * (width_ + 1))];
    return (lo - (a - x0_)) + (b - x0_ - hi) + (p[hi + 1] - p[lo]);
  }
  /// The state of cell (kx, ky); kOut outside the rasterised block. @pre valid().
  std::uint8_t at(std::int64_t kx, std::int64_t ky) const {
    const std::int64_t x = kx - x0_;
    const std::int64_t y = ky - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return kOut;
    return cells_[static_cast<std::size_t>(y * width_ + x)];
  }

 private:
  bool valid_ = false;
  std::int64_t x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<std::uint8_t> cells_;
  std::vector<std::uint8_t> toggles_;
  std::vector<std::int32_t> outside_before_;  // per row: kOut cells among the first i  // per row,
                                              // parity of the edges toggling cells [0, i)
};

}  // namespace gg::gain::detail

#endif  // GG_SRC_GAIN_INSIDE_RASTER_H_
