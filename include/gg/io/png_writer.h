#ifndef GG_IO_PNG_WRITER_H_
#define GG_IO_PNG_WRITER_H_

#include <cstdint>
#include <string>
#include <vector>

namespace gg::io {

/// An 8-bit RGB image in memory.
struct RgbImage {
  int width = 0;
  int height = 0;
  /// Pixel bytes, row-major with the top row first, 3 bytes (r, g, b) per pixel; the size must be
  /// 3 * width * height.
  std::vector<std::uint8_t> rgb;

  /// Sets the pixel in column x, row y (row 0 is the top row).
  /// @throws ConfigError when (x, y) is outside the image or `rgb` has the wrong size.
  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);
};

/// Writes the image as a PNG file (8-bit RGB, uncompressed deflate blocks), without any external
/// library. The file is first written to `path + ".tmp"` and then renamed over `path`, so a
/// failure never leaves a partial file under the final name.
///
/// @param[in] path the output file; an existing file is replaced.
/// @param[in] image the pixels.
/// @throws ConfigError when width or height is not positive or the pixel buffer has the wrong size.
/// @throws InputError naming the path when the file cannot be written (the temporary file is
/// removed).
void writePng(const std::string& path, const RgbImage& image);

}  // namespace gg::io

#endif  // GG_IO_PNG_WRITER_H_
