#include "angular_index.h"

#include <algorithm>

#include "exact_geometry.h"

namespace gg::gain::detail {
namespace {

// Cross product of two directions (each component below 2^31, so the result fits in 63 bits).
inline std::int64_t cross(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
  return ax * by - ay * bx;
}

}  // namespace

void AngularIndex::build(const LatticePolygon& polygon, const LatticePoint& v,
                         const std::vector<std::uint32_t>& near_edges) {
  const std::vector<LatticeEdge>& edges = polygon.edges();
  const std::size_t n = polygon.vertices().size();
  if (stamp_.size() != n) {
    stamp_.assign(n, 0);
    vertex_dir_.assign(n, -1);
    build_id_ = 0;
  }
  if (++build_id_ == 0) {  // the stamp wrapped: clear it once every 2^32 builds
    std::fill(stamp_.begin(), stamp_.end(), 0);
    build_id_ = 1;
  }
  // Collect the endpoints of the near edges once each (edge e joins vertex e to vertex e + 1).
  raw_.clear();
  for (const std::uint32_t e : near_edges) {
    for (std::uint32_t i : {e, e + 1 == n ? 0u : e + 1}) {
      if (stamp_[i] == build_id_) continue;
      stamp_[i] = build_id_;
      vertex_dir_[i] = -1;
      const LatticePoint& p = polygon.vertices()[i];
      const std::int64_t dx = p.x - v.x;
      const std::int64_t dy = p.y - v.y;
      if (dx == 0 && dy == 0) continue;  // the viewpoint itself has no direction
      raw_.push_back(Direction{directionKey(dx, dy), dx, dy, i});
    }
  }
  // Sort by key, then order each run of equal keys exactly (equal keys lie in one quadrant,
  // where the sign of the cross product is the angular order). Runs are rare and short.
  std::sort(raw_.begin(), raw_.end(),
            [](const Direction& a, const Direction& b) { return a.key < b.key; });
  for (std::size_t i = 0; i < raw_.size();) {
    std::size_t j = i + 1;
    while (j < raw_.size() && raw_[j].key == raw_[i].key) ++j;
    if (j - i > 1) {
      std::sort(
          raw_.begin() + static_cast<std::ptrdiff_t>(i),
          raw_.begin() + static_cast<std::ptrdiff_t>(j),
          [](const Direction& a, const Direction& b) { return cross(a.dx, a.dy, b.dx, b.dy) > 0; });
    }
    i = j;
  }
  dirs_.clear();
  for (const Direction& d : raw_) {
    if (dirs_.empty() || dirs_.back().key != d.key ||
        cross(dirs_.back().dx, dirs_.back().dy, d.dx, d.dy) != 0) {
      dirs_.push_back(d);
    }
    vertex_dir_[d.vertex] = static_cast<std::int32_t>(dirs_.size() - 1);
  }
  const int m = static_cast<int>(dirs_.size());
  intervals_ = std::max(m, 1);

  // Candidates: an edge not on a line through v spans the counter-clockwise arc from one
  // endpoint direction to the other (less than a half turn) and covers the intervals between.
  offsets_.assign(static_cast<std::size_t>(intervals_) + 1, 0);
  spans_.clear();
  line_.clear();
  for (const std::uint32_t e : near_edges) {
    const LatticeEdge& ed = edges[e];
    const int ia = vertex_dir_[e];
    const int ib = vertex_dir_[e + 1 == n ? 0 : e + 1];
    const std::int64_t o = orient(v, ed.a, ed.b);
    if (o == 0) {
      if (ia >= 0 && ia == ib) line_.emplace_back(ia, e);
      continue;
    }
    const int first = o > 0 ? ia : ib;
    const int last = o > 0 ? ib : ia;
    const int count = last >= first ? last - first : last - first + m;
    spans_.push_back(Span{e, first, count});
    for (int c = 0, k = first; c < count; ++c, k = (k + 1 == m ? 0 : k + 1)) ++offsets_[k + 1];
  }
  std::sort(line_.begin(), line_.end());
  for (int k = 0; k < intervals_; ++k) offsets_[k + 1] += offsets_[k];
  cover_.resize(offsets_[intervals_] + 1);  // + 1 keeps begin()/end() valid when empty
  std::vector<std::uint32_t>& fill = raw_fill_;
  fill.assign(offsets_.begin(), offsets_.end() - 1);
  // Spans are in increasing edge order, so every candidate list is too.
  for (const Span& sp : spans_) {
    for (int c = 0, k = sp.first; c < sp.count; ++c, k = (k + 1 == m ? 0 : k + 1)) {
      cover_[fill[k]++] = sp.edge;
    }
  }
}

void AngularIndex::buildBins() {
  const int m = static_cast<int>(dirs_.size());
  // Intervals narrower than a half turn, where two cross products decide membership.
  narrow_.assign(static_cast<std::size_t>(intervals_), 0);
  for (int k = 0; k < m && m >= 2; ++k) {
    const Direction& lo = dirs_[k];
    const Direction& hi = dirs_[k + 1 == m ? 0 : k + 1];
    narrow_[k] = cross(lo.dx, lo.dy, hi.dx, hi.dy) > 0 ? 1 : 0;
  }
  // Key bins for an O(1) start of the search in locate().
  std::size_t bins = 16;
  while (bins < 4 * static_cast<std::size_t>(m) && bins < 8192) bins *= 2;
  bin_scale_ = static_cast<double>(bins) / 4.0;
  bin_start_.assign(bins, static_cast<std::uint32_t>(m));
  std::size_t b = 0;
  for (int i = 0; i < m; ++i) {
    const std::size_t bi = std::min(bins - 1, static_cast<std::size_t>(dirs_[i].key * bin_scale_));
    for (; b <= bi; ++b) bin_start_[b] = static_cast<std::uint32_t>(i);
  }
}

int AngularIndex::search(std::int64_t dx, std::int64_t dy) const {
  const int m = static_cast<int>(dirs_.size());
  if (m == 0) return 0;
  const double key = directionKey(dx, dy);
  const std::size_t bin =
      std::min(bin_start_.size() - 1, static_cast<std::size_t>(key * bin_scale_));
  int i = static_cast<int>(bin_start_[bin]);
  // Every direction before i has a smaller key, hence an exactly smaller angle.
  while (i < m && dirs_[i].key < key) ++i;
  while (i < m && dirs_[i].key == key) {
    const std::int64_t c = cross(dirs_[i].dx, dirs_[i].dy, dx, dy);
    if (c == 0) return -1;
    if (c < 0) break;  // dirs_[i] lies after (dx, dy)
    ++i;
  }
  return i == 0 ? m - 1 : i - 1;
}

}  // namespace gg::gain::detail
