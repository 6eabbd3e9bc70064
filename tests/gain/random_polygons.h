// Random labelled polygons and viewpoints for the Graph Gain oracle tests and the fuzz corpus.
// The shapes are built to hit the degenerate cases often: vertices snapped to coarse grids that
// contain the cell centres (so rays through vertices, collinear edges and cells on edges occur),
// viewpoints on vertices, on edges and on cell centres.
#ifndef GG_TESTS_GAIN_RANDOM_POLYGONS_H_
#define GG_TESTS_GAIN_RANDOM_POLYGONS_H_

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"
#include "gg/hull/labeled_polygon.h"

namespace gg::gain::test {

inline double snapTo(double x, double q) { return q > 0.0 ? std::round(x / q) * q : x; }

/// Random labels (passable with probability `p_passable`) and a few blocked vertices.
inline void randomLabels(std::mt19937& rng, hull::LabeledPolygon* p, double p_passable = 0.5) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  p->labels.clear();
  p->blocked.clear();
  for (std::size_t i = 0; i < p->vertices.size(); ++i) {
    const bool pass = u(rng) < p_passable;
    const int pick = static_cast<int>(u(rng) * 2.0);
    p->labels.push_back(pass ? (pick == 0 ? PointLabel::kSuccessful : PointLabel::kUnknown)
                             : (pick == 0 ? PointLabel::kOccupied : PointLabel::kBeyondWindow));
    p->blocked.push_back(u(rng) < 0.1 ? 1 : 0);
  }
}

/// A star-shaped polygon: sorted random angles, random radii, vertices snapped to `snap`.
inline hull::LabeledPolygon starPolygon(std::mt19937& rng, const Vec2& centre, int n, double r_min,
                                        double r_max, double snap) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> radius(r_min, r_max);
  std::vector<double> a(static_cast<std::size_t>(n));
  for (double& x : a) x = angle(rng);
  std::sort(a.begin(), a.end());
  hull::LabeledPolygon p;
  for (const double t : a) {
    const double r = radius(rng);
    const Vec2 q(snapTo(centre.x() + r * std::cos(t), snap),
                 snapTo(centre.y() + r * std::sin(t), snap));
    if (p.vertices.empty() || (q - p.vertices.back()).norm() > 0.0) p.vertices.push_back(q);
  }
  randomLabels(rng, &p);
  return p;
}

/// A rectilinear "skyline": columns of random heights on a grid of `pitch`, counter-clockwise.
/// With `pitch` a multiple of the cell size and `offset` half a cell, edges run through cell
/// centres and vertices sit on them.
inline hull::LabeledPolygon skylinePolygon(std::mt19937& rng, const Vec2& origin, int columns,
                                           double pitch, int max_height) {
  std::uniform_int_distribution<int> h(1, max_height);
  hull::LabeledPolygon p;
  p.vertices.push_back(origin);
  double x = origin.x();
  int prev = 0;
  for (int c = 0; c < columns; ++c) {
    const int height = h(rng);
    if (height != prev) {
      p.vertices.emplace_back(x, origin.y() + prev * pitch);
      p.vertices.emplace_back(x, origin.y() + height * pitch);
    }
    prev = height;
    x += pitch;
  }
  p.vertices.emplace_back(x, origin.y() + prev * pitch);
  p.vertices.emplace_back(x, origin.y());
  // Drop the duplicate first point (origin == (x0, 0)) and consecutive repeats.
  std::vector<Vec2> v;
  for (const Vec2& q : p.vertices) {
    if (v.empty() || (q - v.back()).norm() > 0.0) v.push_back(q);
  }
  while (v.size() > 1 && (v.front() - v.back()).norm() == 0.0) v.pop_back();
  // The walk above goes up the left side; reverse it to make the ring counter-clockwise.
  std::reverse(v.begin(), v.end());
  p.vertices = v;
  randomLabels(rng, &p);
  return p;
}

/// Random vertices in a square: usually a self-intersecting ring.
inline hull::LabeledPolygon randomRing(std::mt19937& rng, const Vec2& centre, int n, double extent,
                                       double snap) {
  std::uniform_real_distribution<double> u(-extent, extent);
  hull::LabeledPolygon p;
  for (int i = 0; i < n; ++i) {
    p.vertices.emplace_back(snapTo(centre.x() + u(rng), snap), snapTo(centre.y() + u(rng), snap));
  }
  randomLabels(rng, &p);
  return p;
}

/// Viewpoints of every kind: uniform in (a margin around) the bounding box, on vertices, on
/// edge midpoints, on cell centres, and snapped to the millimetre.
inline std::vector<Vec3> viewpointsFor(const hull::LabeledPolygon& p, std::mt19937& rng, int count,
                                       double cell) {
  std::vector<Vec3> out;
  if (p.vertices.empty()) return out;
  Vec2 lo = p.vertices[0], hi = p.vertices[0];
  for (const Vec2& q : p.vertices) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  std::uniform_real_distribution<double> ux(lo.x() - 1.0, hi.x() + 1.0);
  std::uniform_real_distribution<double> uy(lo.y() - 1.0, hi.y() + 1.0);
  std::uniform_real_distribution<double> uz(0.3, 1.2);
  std::uniform_int_distribution<std::size_t> pick(0, p.vertices.size() - 1);
  for (int i = 0; i < count; ++i) {
    Vec2 q(ux(rng), uy(rng));
    switch (i % 5) {
      case 1:
        q = p.vertices[pick(rng)];
        break;
      case 2: {
        const std::size_t a = pick(rng);
        q = 0.5 * (p.vertices[a] + p.vertices[(a + 1) % p.vertices.size()]);
        break;
      }
      case 3:
        q = Vec2((std::floor(q.x() / cell) + 0.5) * cell, (std::floor(q.y() / cell) + 0.5) * cell);
        break;
      default:
        break;
    }
    out.emplace_back(snapTo(q.x(), 0.001), snapTo(q.y(), 0.001), snapTo(uz(rng), 0.001));
  }
  return out;
}

}  // namespace gg::gain::test

#endif  // GG_TESTS_GAIN_RANDOM_POLYGONS_H_
