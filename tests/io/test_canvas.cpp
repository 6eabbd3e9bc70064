#include <gtest/gtest.h>

#include "gg/common/error.h"
#include "gg/io/canvas.h"

namespace gg::io {
namespace {

Rgb pixel(const RgbImage& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 3;
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

TEST(CanvasTest, WorldCoordinatesMapToPixelsWithYUp) {
  Canvas c(Vec2(0.0, 0.0), Vec2(10.0, 5.0), 10.0, {255, 255, 255});
  ASSERT_EQ(c.image().width, 100);
  ASSERT_EQ(c.image().height, 50);
  c.fillSquare(Vec2(0.5, 0.5), 1.0, {0, 0, 0});  // bottom-left metre
  EXPECT_EQ(pixel(c.image(), 5, 45), (Rgb{0, 0, 0}));
  EXPECT_EQ(pixel(c.image(), 5, 5), (Rgb{255, 255, 255}));
  c.line(Vec2(0.0, 2.55), Vec2(10.0, 2.55), {255, 0, 0});
  for (int x = 0; x < 100; x += 7) EXPECT_EQ(pixel(c.image(), x, 24), (Rgb{255, 0, 0})) << x;
  c.dot(Vec2(20.0, 20.0), 3.0, {0, 255, 0});  // clipped, no crash
}

TEST(CanvasTest, RejectsEmptyOrHugeImages) {
  EXPECT_THROW(Canvas(Vec2(0, 0), Vec2(0, 1), 10.0, {0, 0, 0}), ConfigError);
  EXPECT_THROW(Canvas(Vec2(0, 0), Vec2(1000, 1), 100.0, {0, 0, 0}), ConfigError);
}

}  // namespace
}  // namespace gg::io
