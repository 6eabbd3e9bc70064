#include "gg/hull/chi_shape.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <queue>

namespace gg::hull {
namespace {

// A boundary edge: edge `idx` of the inside triangle `tri` (opposite its vertex idx).
struct Candidate {
  std::int64_t len2;
  int lo;  // smaller endpoint id
  int hi;  // larger endpoint id
  int tri;
  int idx;
};

// Max-heap order: longer first; among equal lengths the smaller (lo, hi) first.
struct ErodeFirst {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.len2 != b.len2) return a.len2 < b.len2;
    if (a.lo != b.lo) return a.lo > b.lo;
    return a.hi > b.hi;
  }
};

Candidate makeCandidate(const Triangulation& dt, int tri, int idx) {
  const Triangle& t = dt.triangles[static_cast<std::size_t>(tri)];
  const int a = t.v[(idx + 1) % 3];
  const int b = t.v[(idx + 2) % 3];
  return {
      squaredDistance(dt.sites[static_cast<std::size_t>(a)], dt.sites[static_cast<std::size_t>(b)]),
      std::min(a, b), std::max(a, b), tri, idx};
}

// R in whole millimetres, squared; clamped so that the square cannot overflow.
std::int64_t squaredThreshold(double max_edge_length) {
  if (!(max_edge_length > 0.0)) return 0;
  const double mm = std::min(std::round(max_edge_length * 1000.0), 3.0e9);
  const auto r = static_cast<std::int64_t>(mm);
  return r * r;
}

bool isOutside(const std::vector<char>& inside, int nbr) {
  return nbr < 0 || !inside[static_cast<std::size_t>(nbr)];
}

}  // namespace

std::vector<int> chiShape(const Triangulation& dt, double max_edge_length) {
  const std::size_t n = dt.sites.size();
  std::vector<int> ring;
  if (dt.triangles.empty()) {
    if (n == 1) ring = {0};
    if (n >= 2) ring = {0, static_cast<int>(n - 1)};
    return ring;
  }
  const std::int64_t r2 = squaredThreshold(max_edge_length);
  std::vector<char> inside(dt.triangles.size(), 1);
  std::vector<char> on_boundary(n, 0);

  std::vector<Candidate> storage;
  storage.reserve(dt.triangles.size() + 2);
  std::priority_queue<Candidate, std::vector<Candidate>, ErodeFirst> heap(ErodeFirst{},
                                                                          std::move(storage));
  for (std::size_t ti = 0; ti < dt.triangles.size(); ++ti) {
    const Triangle& t = dt.triangles[ti];
    for (int i = 0; i < 3; ++i) {
      if (t.nbr[i] >= 0) continue;
      on_boundary[static_cast<std::size_t>(t.v[(i + 1) % 3])] = 1;
      on_boundary[static_cast<std::size_t>(t.v[(i + 2) % 3])] = 1;
      heap.push(makeCandidate(dt, static_cast<int>(ti), i));
    }
  }

  // Erosion. Nothing longer than the top can appear later (new boundary edges only come from
  // removals of the top), so the first edge not longer than R ends the loop. A rejected edge
  // stays rejected: its opposite vertex never leaves the boundary.
  while (!heap.empty()) {
    const Candidate top = heap.top();
    heap.pop();
    if (top.len2 <= r2) break;
    const Triangle& t = dt.triangles[static_cast<std::size_t>(top.tri)];
    const auto c = static_cast<std::size_t>(t.v[top.idx]);
    if (on_boundary[c] || !inside[static_cast<std::size_t>(top.tri)]) continue;
    inside[static_cast<std::size_t>(top.tri)] = 0;
    on_boundary[c] = 1;
    for (int j = 0; j < 3; ++j) {
      if (j == top.idx) continue;
      // c was interior, so both other edges had inside triangles across them.
      const int g = t.nbr[j];
      assert(g >= 0 && inside[static_cast<std::size_t>(g)]);
      if (g < 0) continue;
      const Triangle& gt = dt.triangles[static_cast<std::size_t>(g)];
      for (int k = 0; k < 3; ++k) {
        if (gt.nbr[k] == top.tri) heap.push(makeCandidate(dt, g, k));
      }
    }
  }

  // Trace the ring from a boundary edge leaving the smallest boundary id. Inside triangles are
  // CCW, so following their boundary edges in triangle order walks the ring CCW.
  int start_tri = -1;
  int start_idx = -1;
  int start_vertex = static_cast<int>(n);
  for (std::size_t ti = 0; ti < dt.triangles.size(); ++ti) {
    if (!inside[ti]) continue;
    const Triangle& t = dt.triangles[ti];
    for (int i = 0; i < 3; ++i) {
      const int a = t.v[(i + 1) % 3];
      if (a < start_vertex && isOutside(inside, t.nbr[i])) {
        start_vertex = a;
        start_tri = static_cast<int>(ti);
        start_idx = i;
      }
    }
  }
  assert(start_tri >= 0);
  if (start_tri < 0) return ring;
  ring.reserve(n);
  int tri = start_tri;
  int idx = start_idx;
  // Each boundary edge is visited once; the bound only guards against a corrupt mesh.
  const std::size_t max_steps = 3 * dt.triangles.size() + 3;
  for (std::size_t steps = 0; steps < max_steps; ++steps) {
    const Triangle& t = dt.triangles[static_cast<std::size_t>(tri)];
    ring.push_back(t.v[(idx + 1) % 3]);
    const int b = t.v[(idx + 2) % 3];
    // Rotate around b through inside triangles until the edge leaving b is a boundary edge.
    int g = tri;
    int j = (idx + 2) % 3;  // b's index in g
    for (std::size_t turn = 0; turn < max_steps; ++turn) {
      const Triangle& gt = dt.triangles[static_cast<std::size_t>(g)];
      const int across = (j + 2) % 3;  // the edge b → gt.v[(j + 1) % 3] is opposite this index
      const int next = gt.nbr[across];
      if (isOutside(inside, next)) {
        tri = g;
        idx = across;
        break;
      }
      const Triangle& nt = dt.triangles[static_cast<std::size_t>(next)];
      g = next;
      j = static_cast<int>(std::find(nt.v.begin(), nt.v.end(), b) - nt.v.begin());
      assert(j < 3);
      if (j >= 3) return ring;
    }
    if (tri == start_tri && idx == start_idx) break;
  }
  return ring;
}

}  // namespace gg::hull
