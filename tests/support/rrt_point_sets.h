#ifndef GG_TESTS_SUPPORT_RRT_POINT_SETS_H_
#define GG_TESTS_SUPPORT_RRT_POINT_SETS_H_

// RRT-like hull inputs in synthetic rooms-and-corridors worlds, for the property tests, the
// benchmark and the fuzz corpus. Deterministic for a given generator state.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::test {

struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool contains(const Vec2& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
};

/// Free space = union of rooms and corridors; `window` is the planner's sliding window and
/// `known` the observed part of the map (free points outside it are frontiers).
struct RoomWorld {
  std::vector<Rect> free;
  Rect bounds;
  Rect window;
  Rect known;
  Vec2 start = Vec2::Zero();

  bool isFree(const Vec2& p) const {
    return std::any_of(free.begin(), free.end(), [&p](const Rect& r) { return r.contains(p); });
  }
};

/// A grid of rooms_x x rooms_y rooms (10 m pitch, 4–8 m wide, centred on their grid cell's centre
/// lines), every horizontal neighbour pair and the first column's vertical pairs joined by
/// corridors 0.8–2.5 m wide, plus random extra vertical corridors.
inline RoomWorld makeRoomWorld(std::mt19937& rng, int rooms_x, int rooms_y) {
  std::uniform_real_distribution<double> size(4.0, 8.0);
  std::uniform_real_distribution<double> width(0.8, 2.5);
  std::uniform_real_distribution<double> shift(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RoomWorld w;
  const double pitch = 10.0;
  for (int j = 0; j < rooms_y; ++j) {
    for (int i = 0; i < rooms_x; ++i) {
      const double cx = (i + 0.5) * pitch;
      const double cy = (j + 0.5) * pitch;
      const double hw = 0.5 * size(rng);
      const double hh = 0.5 * size(rng);
      w.free.push_back({cx - hw, cy - hh, cx + hw, cy + hh});
      if (i + 1 < rooms_x) {
        const double c = cy + shift(rng);
        const double hc = 0.5 * width(rng);
        w.free.push_back({cx, c - hc, cx + pitch, c + hc});
      }
      if (j + 1 < rooms_y && (i == 0 || unit(rng) < 0.4)) {
        const double c = cx + shift(rng);
        const double hc = 0.5 * width(rng);
        w.free.push_back({c - hc, cy, c + hc, cy + pitch});
      }
    }
  }
  w.bounds = {-1.0, -1.0, rooms_x * pitch + 1.0, rooms_y * pitch + 1.0};
  w.start = Vec2(0.5 * pitch, 0.5 * pitch);
  const double wx = rooms_x * pitch * (0.6 + 0.4 * unit(rng));
  const double wy = rooms_y * pitch * (0.6 + 0.4 * unit(rng));
  w.window = {w.bounds.x0, w.bounds.y0, w.bounds.x0 + wx + 1.0, w.bounds.y0 + wy + 1.0};
  const double kx = rooms_x * pitch * (0.3 + 0.7 * unit(rng));
  const double ky = rooms_y * pitch * (0.3 + 0.7 * unit(rng));
  // The start's surroundings are always observed.
  w.known = {w.bounds.x0, w.bounds.y0, std::max(w.bounds.x0 + kx, w.start.x() + 3.0),
             std::max(w.bounds.y0 + ky, w.start.y() + 3.0)};
  return w;
}

/// Grows an RRT from the world's start until it holds `num_points` nodes plus failures. An
/// extension of at most `step` m is walked in 0.1 m increments: leaving the window gives a
/// beyond-window failure at the target, hitting a wall an occupied failure and entering unknown
/// space an unknown failure, each at the first failing sample. `quantum` > 0 snaps samples to
/// that grid, which makes many cocircular points.
inline ExplorationTree growRrt(const RoomWorld& w, std::size_t num_points, std::mt19937& rng,
                               double step = 1.0, double quantum = 0.0) {
  std::uniform_real_distribution<double> ux(w.bounds.x0, w.bounds.x1);
  std::uniform_real_distribution<double> uy(w.bounds.y0, w.bounds.y1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, w.free.size() - 1);
  const auto snap = [quantum](Vec2 p) {
    if (quantum > 0.0) p = (p / quantum).array().round().matrix() * quantum;
    return p;
  };
  ExplorationTree tree;
  tree.nodes.push_back({Vec3(w.start.x(), w.start.y(), 0.75), -1, 0.0});
  std::size_t attempts = 0;
  while (tree.nodes.size() + tree.failures.size() < num_points && attempts++ < 50 * num_points) {
    // Mostly samples in (or just around) a random room or corridor, as an RRT whose sampler
    // knows the explored region; the rest uniform over the world.
    Vec2 q(ux(rng), uy(rng));
    if (unit(rng) < 0.7) {
      const Rect& r = w.free[pick(rng)];
      q = Vec2(r.x0 - 0.5 + (r.x1 - r.x0 + 1.0) * unit(rng),
               r.y0 - 0.5 + (r.y1 - r.y0 + 1.0) * unit(rng));
    }
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
      const double d2 = (tree.nodes[i].position.head<2>() - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    const Vec2 from = tree.nodes[best].position.head<2>();
    const double d = std::sqrt(best_d2);
    if (d < 1e-6) continue;
    const Vec2 target = snap(from + (q - from) * std::min(1.0, step / d));
    const int parent = static_cast<int>(best);
    if (!w.window.contains(target)) {
      tree.failures.push_back(
          {Vec3(target.x(), target.y(), 0.75), PointLabel::kBeyondWindow, parent, 1.0});
      continue;
    }
    const double len = (target - from).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(len / 0.1)));
    bool failed = false;
    for (int s = 1; s <= samples && !failed; ++s) {
      const double f = static_cast<double>(s) / samples;
      const Vec2 p = snap(from + f * (target - from));
      PointLabel label = PointLabel::kSuccessful;
      if (!w.isFree(p)) {
        label = PointLabel::kOccupied;
      } else if (!w.known.contains(p)) {
        label = PointLabel::kUnknown;
      }
      if (label != PointLabel::kSuccessful) {
        tree.failures.push_back({Vec3(p.x(), p.y(), 0.75), label, parent, f});
        failed = true;
      }
    }
    if (!failed) {
      tree.nodes.push_back(
          {Vec3(target.x(), target.y(), 0.75), parent, tree.nodes[best].cost_from_root + len});
      tree.edges.emplace_back(parent, static_cast<int>(tree.nodes.size() - 1));
    }
  }
  return tree;
}

}  // namespace gg::test

#endif  // GG_TESTS_SUPPORT_RRT_POINT_SETS_H_
