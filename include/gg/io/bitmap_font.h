#ifndef GG_IO_BITMAP_FONT_H_
#define GG_IO_BITMAP_FONT_H_

#include <string>

#include "gg/io/canvas.h"
#include "gg/io/png_writer.h"

namespace gg::io {

/// Text for the tools' pictures (legends, scale bars) without a font library: a 5 x 7 pixel
/// bitmap font covering printable ASCII, drawn `scale` x `scale` pixels per font pixel, one font
/// pixel of spacing between characters. Other characters are drawn as '?'.
class BitmapFont {
 public:
  /// @param[in] scale pixels per font pixel (clamped to at least 1).
  explicit BitmapFont(int scale = 2);

  int scale() const { return scale_; }
  /// Width in pixels of `text` (no trailing spacing).
  int width(const std::string& text) const;
  /// Height in pixels of one line: 7 font pixels plus 2 for the descenders of g, p, q, y.
  int height() const { return 9 * scale_; }
  /// Draws `text` with its top-left corner at pixel (x, y); pixels outside the image are clipped.
  void draw(RgbImage* image, int x, int y, const std::string& text, const Rgb& color) const;

 private:
  int scale_;
};

}  // namespace gg::io

#endif  // GG_IO_BITMAP_FONT_H_
