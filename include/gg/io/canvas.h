#ifndef GG_IO_CANVAS_H_
#define GG_IO_CANVAS_H_

#include <array>
#include <cstdint>

#include "gg/common/types.h"
#include "gg/io/png_writer.h"

namespace gg::io {

using Rgb = std::array<std::uint8_t, 3>;

/// Draws in world coordinates (metres, +y up) on an RgbImage covering a rectangle of the plane,
/// for the tools' pictures. Everything outside the image is clipped.
class Canvas {
 public:
  /// An image of `pixels_per_m` over [min, max] (x right, y up), filled with `background`.
  Canvas(const Vec2& min, const Vec2& max, double pixels_per_m, const Rgb& background);

  const RgbImage& image() const { return image_; }
  double pixelsPerMetre() const { return scale_; }

  /// Fills the axis-aligned square of edge `size` centred at `center`.
  void fillSquare(const Vec2& center, double size, const Rgb& color);
  /// A disc of `radius_px` pixels (at least one pixel).
  void dot(const Vec2& p, double radius_px, const Rgb& color);
  /// A straight line `width_px` pixels wide.
  void line(const Vec2& a, const Vec2& b, const Rgb& color, double width_px = 1.0);

 private:
  Vec2 toPixel(const Vec2& p) const;
  void plot(int x, int y, const Rgb& color);

  Vec2 min_;
  double scale_;
  RgbImage image_;
};

}  // namespace gg::io

#endif  // GG_IO_CANVAS_H_
