#ifndef GG_PLANNERS_PLANAR_NEAREST_H_
#define GG_PLANNERS_PLANAR_NEAREST_H_

#include <cstddef>
#include <vector>

#include "gg/common/types.h"

namespace gg::planners {

/// Exact nearest neighbour in x/y over points that are only ever appended (the exploration
/// graph's nodes during one solve): a 2-d tree grown by insertion, ties broken towards the
/// lowest index, so that it returns exactly what a linear scan over the points in insertion
/// order returns (the scan stays in the tests as the oracle).
///
/// The planner asks for the nearest node once or twice per sampling attempt, tens of thousands
/// of times per solve in a saturated window; the linear scan over a few hundred nodes was a
/// tenth of the exploration loop. Insertion does not rebalance: the graph's nodes arrive in
/// random order around the robot, so the depth stays logarithmic in practice, and a degenerate
/// order only makes queries slower, never wrong. Not thread safe.
class PlanarNearest {
 public:
  /// Forgets every point (keeps the storage).
  void clear();
  /// Appends a point; its index is the previous size().
  void add(const Vec2& p);
  std::size_t size() const { return nodes_.size(); }
  /// The index of the point nearest to `q` (squared Euclidean distance in x/y; ties: the
  /// lowest index). Requires size() > 0.
  std::size_t nearest(const Vec2& q) const;

 private:
  struct Node {
    Vec2 p;
    int child[2] = {-1, -1};  // [0]: coordinate below the split, [1]: at or above it
    int axis = 0;
  };
  std::vector<Node> nodes_;
  mutable std::vector<int> stack_;  // query scratch, reused
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_PLANAR_NEAREST_H_
