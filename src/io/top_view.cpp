#include "gg/io/top_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gg/io/bitmap_font.h"
#include "gg/io/canvas.h"

namespace gg::io {

namespace {

constexpr int kGap = 12;  // pixels between two storeys' panels

}  // namespace

RgbImage renderTopView(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                       int min_pixels) {
  const int longest = std::max(floor.nx, floor.ny);
  const int scale = std::clamp((min_pixels + longest - 1) / std::max(1, longest), 1,
                               std::max(1, 4096 / std::max(1, longest)));
  // One panel for a single storey (the per-column view); one per storey, left to right from the
  // lowest, for a world of several, each labelled with its storey and mean ground.
  const int panels = floor.storey_columns.empty() ? 1 : static_cast<int>(floor.storeys.size());
  const BitmapFont font(2);
  const int label = panels > 1 ? font.height() + 6 : 0;
  const int panel_w = floor.nx * scale;
  RgbImage img;
  img.width = panels * panel_w + (panels - 1) * kGap;
  img.height = floor.ny * scale + label;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 255);
  using Column = world::FloorAnalysis::Column;
  for (int p = 0; p < panels; ++p) {
    const std::vector<Column>& columns = panels > 1 ? floor.storey_columns[p] : floor.columns;
    const int x0 = p * (panel_w + kGap);
    for (int j = 0; j < floor.ny; ++j) {
      for (int i = 0; i < floor.nx; ++i) {
        const std::size_t id = floor.index(i, j);
        // One storey: the column's view; several: whether the column has a cell of this one.
        const bool reachable = panels > 1 ? floor.storeyCell(id, p) >= 0 : floor.reachable[id] != 0;
        std::uint8_t r = 0, g = 0, b = 0;
        if (columns[id] == Column::kObstacle) {
          r = g = b = 70;
        } else if (reachable) {
          r = 150, g = 215, b = 140;
        } else if (columns[id] == Column::kFloor) {
          r = g = b = 200;
        }
        for (int dy = 0; dy < scale; ++dy) {
          for (int dx = 0; dx < scale; ++dx) {
            img.set(x0 + i * scale + dx, label + (floor.ny - 1 - j) * scale + dy, r, g, b);
          }
        }
      }
    }
    if (panels > 1) {
      char text[64];
      std::snprintf(text, sizeof text, "storey %d, ground %.1f m", p, floor.storeys[p].mean_ground);
      font.draw(&img, x0 + 2, 2, text, Rgb{0, 0, 0});
    }
  }
  // The start: a red disc of the robot's size (at least 4 px) and a tick along the heading, in
  // the start storey's panel.
  const world::DenseGrid& grid = truth.grid();
  const double px_per_m = scale / grid.resolution();
  const Aabb box = grid.bounds();
  const int x0 = panels > 1 ? floor.start_storey * (panel_w + kGap) : 0;
  const double sx = x0 + (truth.start().x - box.min.x()) * px_per_m;
  const double sy = img.height - (truth.start().y - box.min.y()) * px_per_m;
  const double radius = std::max(4.0, 0.3 * px_per_m);
  const auto plot = [&](double x, double y) {
    const int xi = static_cast<int>(x), yi = static_cast<int>(y);
    if (xi >= x0 && yi >= label && xi < x0 + panel_w && yi < img.height) {
      img.set(xi, yi, 220, 30, 30);
    }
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
