// The directions around one viewpoint, split at the hull vertices near it (internal).
#ifndef GG_SRC_GAIN_ANGULAR_INDEX_H_
#define GG_SRC_GAIN_ANGULAR_INDEX_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "lattice_polygon.h"

namespace gg::gain::detail {

/// A monotone key of the direction (dx, dy) != 0 in [0, 4): the quadrant plus a "diamond"
/// ratio. The ratio is one correctly rounded division of exact integers, so the key never
/// inverts the exact angular order, and proportional vectors get the same key. Only keys that
/// are equal need an exact tie-break (a cross product).
inline double directionKey(std::int64_t dx, std::int64_t dy) {
  const double x = static_cast<double>(dx);
  const double y = static_cast<double>(dy);
  if (dy >= 0) return dx > 0 ? y / (x + y) : 1.0 + (-x) / (y - x);
  return dx < 0 ? 2.0 + (-y) / (-x - y) : 3.0 + x / (x - y);
}

/// The circle of directions around a viewpoint v, cut at the directions of the endpoints of
/// the edges near v ("vertex directions"), sorted counter-clockwise from +x. The open arc
/// between vertex direction k and k + 1 is interval k; each interval lists the edges whose
/// angular span covers it ("candidates"). A segment v -> c can only meet an edge e when the
/// direction of c lies in e's closed span, so the candidates of c's interval are the only
/// edges to test, and a c exactly on a vertex direction must test every near edge. Edges on a
/// line through v have an empty span and matter only on vertex directions.
class AngularIndex {
 public:
  /// Builds the index for v over `near_edges` (increasing edge indices) of `polygon`.
  void build(const LatticePolygon& polygon, const LatticePoint& v,
             const std::vector<std::uint32_t>& near_edges);
  /// Prepares locate() (hint test and key bins); call once after build() before locate().
  void buildBins();

  /// Number of intervals (>= 1).
  int intervalCount() const { return intervals_; }
  /// Number of distinct vertex directions; direction k bounds intervals k - 1 and k.
  int directionCount() const { return static_cast<int>(dirs_.size()); }
  std::int64_t directionX(int k) const { return dirs_[static_cast<std::size_t>(k)].dx; }
  std::int64_t directionY(int k) const { return dirs_[static_cast<std::size_t>(k)].dy; }
  /// The near edges on a ray from v (v on the edge's line but not on the edge): both endpoints
  /// on one direction k. As (k, edge) pairs sorted by k; an edge through v is not listed.
  const std::vector<std::pair<int, std::uint32_t>>& lineEdges() const { return line_; }
  /// The interval of direction (dx, dy) != 0, or -1 when it is exactly a vertex direction.
  /// `hint` is an interval to try first (consecutive cells usually share one); the test is two
  /// exact cross products, with no division.
  int locate(std::int64_t dx, std::int64_t dy, int hint) const {
    if (hint >= 0 && narrow_[static_cast<std::size_t>(hint)] != 0) {
      const Direction& lo = dirs_[static_cast<std::size_t>(hint)];
      const Direction& hi = dirs_[static_cast<std::size_t>(hint + 1 == intervals_ ? 0 : hint + 1)];
      if (lo.dx * dy - lo.dy * dx > 0 && dx * hi.dy - dy * hi.dx > 0) return hint;
    }
    return search(dx, dy);
  }
  /// The candidate edges of interval k, in increasing edge index.
  const std::uint32_t* begin(int k) const { return &cover_[offsets_[k]]; }
  const std::uint32_t* end(int k) const { return &cover_[offsets_[k + 1]]; }

 private:
  int search(std::int64_t dx, std::int64_t dy) const;

  struct Direction {
    double key;
    std::int64_t dx;
    std::int64_t dy;
    std::uint32_t vertex;
  };

  std::vector<Direction> dirs_;           // unique vertex directions, sorted
  std::vector<Direction> raw_;            // scratch: one entry per near vertex
  std::vector<std::uint8_t> narrow_;      // per interval: spans less than a half turn
  std::vector<std::int32_t> vertex_dir_;  // per polygon vertex: index into dirs_
  std::vector<std::uint32_t> stamp_;      // per polygon vertex: build() that collected it
  std::uint32_t build_id_ = 0;
  std::vector<std::uint32_t> offsets_;  // CSR of the candidates per interval
  std::vector<std::uint32_t> cover_;
  std::vector<std::pair<int, std::uint32_t>> line_;
  std::vector<std::uint32_t> raw_fill_;  // scratch: next free slot per interval
  struct Span {
    std::uint32_t edge;
    int first;  // first interval covered
    int count;  // number of intervals covered
  };
  std::vector<Span> spans_;               // scratch
  std::vector<std::uint32_t> bin_start_;  // first direction whose key bin is >= b
  double bin_scale_ = 0.0;
  int intervals_ = 1;
};

}  // namespace gg::gain::detail

#endif  // GG_SRC_GAIN_ANGULAR_INDEX_H_
