#include "gg/io/canvas.h"

#include <algorithm>
#include <cmath>

#include "gg/common/config_checks.h"

namespace gg::io {

Canvas::Canvas(const Vec2& min, const Vec2& max, double pixels_per_m, const Rgb& background)
    : min_(min), scale_(pixels_per_m) {
  ConfigChecker c("canvas");
  c.positive("pixels_per_m", pixels_per_m);
  c.require(min.allFinite() && max.allFinite() && (max.array() > min.array()).all(),
            "the drawn rectangle must be finite and non-empty");
  c.require((max - min).maxCoeff() * pixels_per_m <= 8192.0, "the image would exceed 8192 pixels");
  c.throwIfAny();
  image_.width = std::max(1, static_cast<int>(std::ceil((max.x() - min.x()) * scale_)));
  image_.height = std::max(1, static_cast<int>(std::ceil((max.y() - min.y()) * scale_)));
  image_.rgb.resize(static_cast<std::size_t>(image_.width) * image_.height * 3);
  for (std::size_t i = 0; i < image_.rgb.size(); i += 3) {
    std::copy(background.begin(), background.end(), image_.rgb.begin() + i);
  }
}

Vec2 Canvas::toPixel(const Vec2& p) const {
  return Vec2((p.x() - min_.x()) * scale_, image_.height - (p.y() - min_.y()) * scale_);
}

void Canvas::plot(int x, int y, const Rgb& c) {
  if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
  image_.set(x, y, c[0], c[1], c[2]);
}

void Canvas::fillSquare(const Vec2& center, double size, const Rgb& color) {
  const Vec2 a = toPixel(center - Vec2::Constant(0.5 * size));
  const Vec2 b = toPixel(center + Vec2::Constant(0.5 * size));
  for (int y = static_cast<int>(std::floor(b.y())); y < static_cast<int>(std::ceil(a.y())); ++y) {
    for (int x = static_cast<int>(std::floor(a.x())); x < static_cast<int>(std::ceil(b.x())); ++x) {
      plot(x, y, color);
    }
  }
}

void Canvas::dot(const Vec2& p, double radius_px, const Rgb& color) {
  const Vec2 c = toPixel(p);
  const double r = std::max(0.5, radius_px);
  for (int y = static_cast<int>(std::floor(c.y() - r)); y <= static_cast<int>(c.y() + r); ++y) {
    for (int x = static_cast<int>(std::floor(c.x() - r)); x <= static_cast<int>(c.x() + r); ++x) {
      if ((x + 0.5 - c.x()) * (x + 0.5 - c.x()) + (y + 0.5 - c.y()) * (y + 0.5 - c.y()) <= r * r) {
        plot(x, y, color);
      }
    }
  }
}

void Canvas::line(const Vec2& a, const Vec2& b, const Rgb& color, double width_px) {
  const Vec2 pa = toPixel(a), pb = toPixel(b);
  const double len = (pb - pa).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = pa + (pb - pa) * (static_cast<double>(i) / steps);
    const double r = 0.5 * width_px;
    if (r <= 0.5) {
      plot(static_cast<int>(p.x()), static_cast<int>(p.y()), color);
      continue;
    }
    for (int y = static_cast<int>(p.y() - r); y <= static_cast<int>(p.y() + r); ++y) {
      for (int x = static_cast<int>(p.x() - r); x <= static_cast<int>(p.x() + r); ++x)
        plot(x, y, color);
    }
  }
}

}  // namespace gg::io
