#include "gg/io/top_view.h"

#include <algorithm>
#include <cmath>

namespace gg::io {

RgbImage renderTopView(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       int min_pixels) {
  const int longest = std::max(floor.nx, floor.ny);
  const int scale = std::clamp((min_pixels + longest - 1) / std::max(1, longest), 1,
                               std::max(1, 4096 / std::max(1, longest)));
  RgbImage img;
  img.width = floor.nx * scale;
  img.height = floor.ny * scale;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 0);
  using Column = world::FloorAnalysis::Column;
  for (int j = 0; j < floor.ny; ++j) {
    for (int i = 0; i < floor.nx; ++i) {
      const std::size_t id = floor.index(i, j);
      std::uint8_t r = 0, g = 0, b = 0;
      if (floor.columns[id] == Column::kObstacle) {
        r = g = b = 70;
      } else if (floor.reachable[id]) {
        r = 150, g = 215, b = 140;
      } else if (floor.columns[id] == Column::kFloor) {
        r = g = b = 200;
      }
      for (int dy = 0; dy < scale; ++dy) {
        for (int dx = 0; dx < scale; ++dx) {
          img.set(i * scale + dx, (floor.ny - 1 - j) * scale + dy, r, g, b);
        }
      }
    }
  }
  // The start: a red disc of the robot's size (at least 4 px) and a tick along the heading.
  const world::DenseGrid& grid = truth.grid();
  const double px_per_m = scale / grid.resolution();
  const Aabb box = grid.bounds();
  const double sx = (truth.start().x - box.min.x()) * px_per_m;
  const double sy = img.height - (truth.start().y - box.min.y()) * px_per_m;
  const double radius = std::max(4.0, 0.3 * px_per_m);
  const auto plot = [&](double x, double y) {
    const int xi = static_cast<int>(x), yi = static_cast<int>(y);
    if (xi >= 0 && yi >= 0 && xi < img.width && yi < img.height) img.set(xi, yi, 220, 30, 30);
  };
  for (double dy = -radius; dy <= radius; dy += 0.5) {
    for (double dx = -radius; dx <= radius; dx += 0.5) {
      if (dx * dx + dy * dy <= radius * radius) plot(sx + dx, sy + dy);
    }
  }
  for (double t = 0.0; t <= 3.0 * radius; t += 0.5) {
    plot(sx + t * std::cos(truth.start().yaw), sy - t * std::sin(truth.start().yaw));
  }
  return img;
}

}  // namespace gg::io
