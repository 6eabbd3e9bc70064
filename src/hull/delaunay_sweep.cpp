// The Delaunay triangulation by a sorted sweep with Lawson flips and exact integer predicates.
// Boost.Polygon's Voronoi dual (delaunay_2d.cpp) is the reference it is tested against and the
// fallback for site sets too wide for the exact in-circle test below.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "delaunay_links.h"

#include "gg/hull/delaunay_2d.h"

namespace gg::hull {
namespace {

__extension__ using Int128 = __int128;

// Sites whose bounding box is wider than this (mm, 536 km) go to the Voronoi dual: below it
// every lifted term of inCircle() stays under 2^120, exact in 128 bits.
constexpr std::int64_t kMaxSweepExtent = std::int64_t{1} << 29;

// > 0 when d lies strictly inside the circle through the counter-clockwise triangle (a, b, c),
// 0 when on it, < 0 outside. Exact for sites within kMaxSweepExtent of each other.
int inCircle(const SitePoint& a, const SitePoint& b, const SitePoint& c, const SitePoint& d) {
  const std::int64_t adx = std::int64_t{a.x} - d.x, ady = std::int64_t{a.y} - d.y;
  const std::int64_t bdx = std::int64_t{b.x} - d.x, bdy = std::int64_t{b.y} - d.y;
  const std::int64_t cdx = std::int64_t{c.x} - d.x, cdy = std::int64_t{c.y} - d.y;
  const Int128 alift = Int128{adx} * adx + Int128{ady} * ady;
  const Int128 blift = Int128{bdx} * bdx + Int128{bdy} * bdy;
  const Int128 clift = Int128{cdx} * cdx + Int128{cdy} * cdy;
  const Int128 det = alift * (Int128{bdx} * cdy - Int128{bdy} * cdx) +
                     blift * (Int128{cdx} * ady - Int128{cdy} * adx) +
                     clift * (Int128{adx} * bdy - Int128{ady} * bdx);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

int indexOf(const Triangle& t, int vertex) {
  return t.v[0] == vertex ? 0 : (t.v[1] == vertex ? 1 : 2);
}

// Replaces t's link to `from` by `to`.
void relink(Triangle& t, int from, int to) {
  for (int& n : t.nbr) {
    if (n == from) {
      n = to;
      return;
    }
  }
}

// Sites sorted lexicographically and distinct: each new site lies outside the hull of the
// previous ones (it is their lexicographic maximum), and the hull edges it sees form one chain
// through the previous site. Fan triangles onto that chain, then restore the Delaunay property
// by flipping the edges opposite the new site (Lawson). The triangles of a cocircular polygon
// are re-split as the Voronoi dual splits them (a fan from the smallest id), so both give the
// same triangle set.
class Sweep {
 public:
  explicit Sweep(const std::vector<SitePoint>& sites)
      : s_(sites), next_(sites.size(), -1), prev_(sites.size(), -1), edge_tri_(sites.size(), -1) {}

  std::vector<Triangle> run() {
    const int n = static_cast<int>(s_.size());
    int k = 2;
    while (k < n && orient2d(s_[0], s_[1], s_[k]) == 0) ++k;
    if (k >= n) return {};  // all collinear
    seed(k);
    for (int p = k + 1; p < n; ++p) insert(p);
    mergeCocircular();
    detail::linkNeighbours(s_.size(), tris_);
    return std::move(tris_);
  }

 private:
  int add(int a, int b, int c) {
    tris_.push_back({{a, b, c}, {-1, -1, -1}});
    return static_cast<int>(tris_.size()) - 1;
  }

  // Sites 0 .. k-1 are collinear (sorted along their line), site k is not on it: a fan.
  void seed(int k) {
    const bool left = orient2d(s_[0], s_[1], s_[k]) > 0;
    for (int i = 0; i + 1 < k; ++i) {
      // Edge (lo, hi) of the chain, counter-clockwise with k: v = {k, lo, hi} or {k, hi, lo}.
      const int t = left ? add(k, i, i + 1) : add(k, i + 1, i);
      if (i > 0) {
        // The edge k-i is shared with the previous triangle.
        Triangle& prev = tris_[static_cast<std::size_t>(t - 1)];
        Triangle& cur = tris_[static_cast<std::size_t>(t)];
        prev.nbr[left ? 1 : 2] = t;
        cur.nbr[left ? 2 : 1] = t - 1;
      }
    }
    // The counter-clockwise hull and, per hull vertex, the triangle on its outgoing edge.
    const int last = k - 2;  // index of the fan's last triangle
    if (left) {
      for (int i = 0; i + 1 < k; ++i) link(i, i + 1, i);
      link(k - 1, k, last);
      link(k, 0, 0);
    } else {
      for (int i = k - 1; i > 0; --i) link(i, i - 1, i - 1);
      link(0, k, 0);
      link(k, k - 1, last);
    }
  }

  void link(int a, int b, int tri) {
    next_[static_cast<std::size_t>(a)] = b;
    prev_[static_cast<std::size_t>(b)] = a;
    edge_tri_[static_cast<std::size_t>(a)] = tri;
  }

  bool visible(int a, int p) const {
    return orient2d(s_[static_cast<std::size_t>(a)], s_[static_cast<std::size_t>(next_[a])],
                    s_[static_cast<std::size_t>(p)]) < 0;
  }

  void insert(int p) {
    // The visible chain L -> ... -> R contains an edge at the previous site p - 1.
    int lo = p - 1, hi = p - 1;
    while (visible(hi, p)) hi = next_[static_cast<std::size_t>(hi)];
    while (visible(prev_[static_cast<std::size_t>(lo)], p))
      lo = prev_[static_cast<std::size_t>(lo)];
    int previous = -1;
    int first = -1;
    for (int a = lo; a != hi;) {
      const int b = next_[static_cast<std::size_t>(a)];
      const int old = edge_tri_[static_cast<std::size_t>(a)];
      // {p, b, a} is counter-clockwise (p sees a -> b from outside); nbr[0] is across a -> b.
      const int t = add(p, b, a);
      Triangle& nt = tris_[static_cast<std::size_t>(t)];
      nt.nbr[0] = old;
      Triangle& ot = tris_[static_cast<std::size_t>(old)];
      ot.nbr[static_cast<std::size_t>(3 - indexOf(ot, a) - indexOf(ot, b))] = t;
      if (previous >= 0) {
        nt.nbr[1] = previous;                                  // edge a -> p
        tris_[static_cast<std::size_t>(previous)].nbr[2] = t;  // edge p -> a
      } else {
        first = t;
      }
      previous = t;
      if (a != lo) edge_tri_[static_cast<std::size_t>(a)] = -1;  // no longer on the hull
      a = b;
    }
    link(lo, p, first);
    link(p, hi, previous);
    for (int t = first; t <= previous; ++t) legalize(t);
  }

  // Flips the edges opposite site t.v[0] (the new site) until they are locally Delaunay.
  void legalize(int start) {
    stack_.clear();
    stack_.push_back(start);
    while (!stack_.empty()) {
      const int t = stack_.back();
      stack_.pop_back();
      Triangle& tt = tris_[static_cast<std::size_t>(t)];
      const int u = tt.nbr[0];
      if (u < 0) continue;
      Triangle& ut = tris_[static_cast<std::size_t>(u)];
      const int j = ut.nbr[0] == t ? 0 : (ut.nbr[1] == t ? 1 : 2);
      const int p = tt.v[0], a = tt.v[1], b = tt.v[2], d = ut.v[static_cast<std::size_t>(j)];
      const auto site = [this](int i) -> const SitePoint& {
        return s_[static_cast<std::size_t>(i)];
      };
      if (inCircle(site(p), site(a), site(b), site(d)) <= 0) continue;
      const int n_pa = tt.nbr[2], n_bp = tt.nbr[1];
      const int n_ad = ut.nbr[static_cast<std::size_t>((j + 1) % 3)];
      const int n_db = ut.nbr[static_cast<std::size_t>((j + 2) % 3)];
      tt = {{p, a, d}, {n_ad, u, n_pa}};
      ut = {{p, d, b}, {n_db, n_bp, t}};
      if (n_ad >= 0) {
        relink(tris_[static_cast<std::size_t>(n_ad)], u, t);
      } else {
        edge_tri_[static_cast<std::size_t>(a)] = t;  // hull edge a -> d
      }
      if (n_bp >= 0) {
        relink(tris_[static_cast<std::size_t>(n_bp)], t, u);
      } else {
        edge_tri_[static_cast<std::size_t>(b)] = u;  // hull edge b -> p
      }
      stack_.push_back(t);
      stack_.push_back(u);
    }
  }

  int find(std::vector<int>& parent, int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }

  // Triangles joined by an edge whose far vertex lies on their circle share that circle: each
  // maximal group is one cocircular convex polygon, re-split by a fan from its smallest id.
  void mergeCocircular() {
    const int m = static_cast<int>(tris_.size());
    std::vector<int> parent;
    bool any = false;
    for (int t = 0; t < m; ++t) {
      const Triangle& tt = tris_[static_cast<std::size_t>(t)];
      for (int i = 0; i < 3; ++i) {
        const int u = tt.nbr[static_cast<std::size_t>(i)];
        if (u <= t) continue;
        const Triangle& ut = tris_[static_cast<std::size_t>(u)];
        const int d = ut.v[static_cast<std::size_t>(3 - indexOf(ut, tt.v[(i + 1) % 3]) -
                                                    indexOf(ut, tt.v[(i + 2) % 3]))];
        const auto site = [this](int k) -> const SitePoint& {
          return s_[static_cast<std::size_t>(k)];
        };
        if (inCircle(site(tt.v[0]), site(tt.v[1]), site(tt.v[2]), site(d)) != 0) continue;
        if (!any) {
          parent.resize(static_cast<std::size_t>(m));
          std::iota(parent.begin(), parent.end(), 0);
          any = true;
        }
        parent[static_cast<std::size_t>(find(parent, t))] = find(parent, u);
      }
    }
    if (!any) return;
    // Per group: its boundary edges a -> b (counter-clockwise), walked from the smallest id.
    std::vector<std::pair<int, std::pair<int, int>>> boundary;  // (group, (a, b))
    std::vector<Triangle> kept;
    kept.reserve(tris_.size());
    std::vector<int> size(static_cast<std::size_t>(m), 0);
    for (int t = 0; t < m; ++t) ++size[static_cast<std::size_t>(find(parent, t))];
    for (int t = 0; t < m; ++t) {
      const Triangle& tt = tris_[static_cast<std::size_t>(t)];
      const int g = find(parent, t);
      if (size[static_cast<std::size_t>(g)] == 1) {
        kept.push_back(tt);
        continue;
      }
      for (int i = 0; i < 3; ++i) {
        const int u = tt.nbr[static_cast<std::size_t>(i)];
        if (u >= 0 && find(parent, u) == g) continue;
        boundary.push_back({g, {tt.v[(i + 1) % 3], tt.v[(i + 2) % 3]}});
      }
    }
    std::sort(boundary.begin(), boundary.end());
    std::vector<int> ring;
    for (std::size_t lo = 0; lo < boundary.size();) {
      std::size_t hi = lo;
      while (hi < boundary.size() && boundary[hi].first == boundary[lo].first) ++hi;
      // Sorted by start vertex within the group: the first edge leaves the smallest id.
      ring.clear();
      int v = boundary[lo].second.first;
      for (std::size_t steps = 0; steps < hi - lo; ++steps) {
        ring.push_back(v);
        const auto it = std::lower_bound(boundary.begin() + static_cast<std::ptrdiff_t>(lo),
                                         boundary.begin() + static_cast<std::ptrdiff_t>(hi),
                                         std::make_pair(boundary[lo].first, std::make_pair(v, -1)));
        v = it->second.second;
        if (v == ring.front()) break;
      }
      for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
        kept.push_back({{ring[0], ring[i], ring[i + 1]}, {-1, -1, -1}});
      }
      lo = hi;
    }
    tris_ = std::move(kept);
  }

  const std::vector<SitePoint>& s_;
  std::vector<Triangle> tris_;
  std::vector<int> next_, prev_;  // per site: counter-clockwise hull neighbours
  std::vector<int> edge_tri_;     // per hull site: the triangle on its outgoing hull edge
  std::vector<int> stack_;
};

}  // namespace

Triangulation delaunay(const std::vector<SitePoint>& points) {
  Triangulation dt;
  dt.sites = points;
  if (!std::is_sorted(dt.sites.begin(), dt.sites.end()) ||
      std::adjacent_find(dt.sites.begin(), dt.sites.end()) != dt.sites.end()) {
    std::sort(dt.sites.begin(), dt.sites.end());
    dt.sites.erase(std::unique(dt.sites.begin(), dt.sites.end()), dt.sites.end());
  }
  if (dt.sites.size() < 3) return dt;
  std::int32_t y_lo = dt.sites.front().y, y_hi = y_lo;
  for (const SitePoint& s : dt.sites) {
    y_lo = std::min(y_lo, s.y);
    y_hi = std::max(y_hi, s.y);
  }
  const std::int64_t wide =
      std::max(std::int64_t{dt.sites.back().x} - dt.sites.front().x, std::int64_t{y_hi} - y_lo);
  if (wide > kMaxSweepExtent) return delaunayVoronoi(dt.sites);
  dt.triangles = Sweep(dt.sites).run();
  return dt;
}

}  // namespace gg::hull
