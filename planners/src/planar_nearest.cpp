#include "gg/planners/planar_nearest.h"

#include <limits>

namespace gg::planners {

void PlanarNearest::clear() { nodes_.clear(); }

void PlanarNearest::add(const Vec2& p) {
  const int index = static_cast<int>(nodes_.size());
  Node n;
  n.p = p;
  if (nodes_.empty()) {
    nodes_.push_back(n);
    return;
  }
  int at = 0;
  for (;;) {
    Node& parent = nodes_[at];
    const int side = p[parent.axis] < parent.p[parent.axis] ? 0 : 1;
    if (parent.child[side] < 0) {
      parent.child[side] = index;
      n.axis = 1 - parent.axis;
      break;
    }
    at = parent.child[side];
  }
  nodes_.push_back(n);
}

std::size_t PlanarNearest::nearest(const Vec2& q) const {
  // Depth first, the query's side of each split first. A subtree across a split is visited when
  // the split is not farther than the best distance so far (not only nearer), so that a point
  // at exactly that distance with a lower index is still found.
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  stack_.clear();
  stack_.push_back(0);
  // Entries >= 0 are nodes to visit; an entry -(k + 2) is node k's far side, whose split is
  // tested against the best distance when it is popped, after the near side was searched.
  while (!stack_.empty()) {
    const int e = stack_.back();
    stack_.pop_back();
    if (e < -1) {
      const Node& n = nodes_[-e - 2];
      const double d = q[n.axis] - n.p[n.axis];
      const int far = n.child[d < 0.0 ? 1 : 0];
      if (far >= 0 && d * d <= best_d2) stack_.push_back(far);
      continue;
    }
    const Node& n = nodes_[e];
    const double d2 = (n.p - q).squaredNorm();
    if (d2 < best_d2 || (d2 == best_d2 && e < best)) {
      best_d2 = d2;
      best = e;
    }
    const double d = q[n.axis] - n.p[n.axis];
    const int near = n.child[d < 0.0 ? 0 : 1];
    stack_.push_back(-e - 2);
    if (near >= 0) stack_.push_back(near);
  }
  return static_cast<std::size_t>(best);
}

}  // namespace gg::planners
