#include <algorithm>
#include <array>
#include <string>

#include <gtest/gtest.h>

#include "gg/io/bitmap_font.h"

namespace gg::io {
namespace {

RgbImage blank(int w, int h) {
  RgbImage img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<std::size_t>(w) * h * 3, 255);
  return img;
}

// The bounding box of the non-white pixels: {min x, min y, max x, max y}, or -1s if none.
std::array<int, 4> inked(const RgbImage& img) {
  std::array<int, 4> box{-1, -1, -1, -1};
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3] == 255) continue;
      if (box[0] < 0) box = {x, y, x, y};
      box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y)};
    }
  }
  return box;
}

TEST(BitmapFontTest, MeasuresAndDrawsWithinTheMeasuredBox) {
  const BitmapFont font(2);
  EXPECT_EQ(font.width(""), 0);
  EXPECT_EQ(font.width("H"), 10);
  EXPECT_EQ(font.width("HH"), 22);  // one font pixel of spacing between characters
  EXPECT_EQ(font.height(), 18);
  RgbImage img = blank(60, 30);
  font.draw(&img, 5, 3, "Hl", {0, 0, 0});
  // 'H' fills its 5 x 7 cell's corners: columns 5..14, rows 3..16.
  const auto box = inked(img);
  EXPECT_EQ(box[0], 5);
  EXPECT_EQ(box[1], 3);
  EXPECT_LE(box[2], 5 + font.width("Hl") - 1);
  EXPECT_EQ(box[3], 3 + 14 - 1);
}

TEST(BitmapFontTest, DescendersGoBelowTheLineAndAllCharactersDraw) {
  const BitmapFont font(1);
  RgbImage a = blank(10, 12), g = blank(10, 12);
  font.draw(&a, 0, 0, "a", {0, 0, 0});
  font.draw(&g, 0, 0, "g", {0, 0, 0});
  EXPECT_EQ(inked(a)[3], 6);
  EXPECT_EQ(inked(g)[3], 8);
  for (char c = '!'; c <= '~'; ++c) {
    RgbImage img = blank(8, 10);
    font.draw(&img, 0, 0, std::string(1, c), {0, 0, 0});
    EXPECT_GE(inked(img)[0], 0) << "'" << c << "' draws nothing";
  }
}

TEST(BitmapFontTest, ClipsAtTheImageEdges) {
  const BitmapFont font(3);
  RgbImage img = blank(20, 10);
  font.draw(&img, -7, -5, "clipped text", {10, 20, 30});
  font.draw(&img, 15, 8, "W", {10, 20, 30});
  EXPECT_GE(inked(img)[0], 0);
}

}  // namespace
}  // namespace gg::io
