// ExplorationRRG: one extension attempt, the RRG connections, the failure records, and what a
// new iteration takes over from the previous one (seed nodes, carried V_ch).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_rrg.h"

namespace gg::planners {

namespace ob = ompl::base;

namespace {

PointLabel labelOf(map::StateClass c) {
  switch (c) {
    case map::StateClass::kUnknown:
      return PointLabel::kUnknown;
    case map::StateClass::kOutsideWindow:
      return PointLabel::kBeyondWindow;
    default:
      return PointLabel::kOccupied;
  }
}

}  // namespace

bool ExplorationRRG::insideWindow(const Vec3& p) const {
  return std::abs(p.x() - root_position_.x()) <= window_half_x_ &&
         std::abs(p.y() - root_position_.y()) <= window_half_y_;
}

void ExplorationRRG::sampleInWindow(ob::State* out) {
  if (!exploring() || !adapter_->planar()) {
    sampler_->sampleUniform(out);
    return;
  }
  if (bridge_bias_ > 0.0 && classifier_ != nullptr && rng().uniform01() < bridge_bias_) {
    Vec3 p;
    if (bridgeSample(&p)) {
      adapter_->setPosition(out, p);
      adapter_->setYaw(out, rng().uniformReal(-M_PI, M_PI));
      if (si_->satisfiesBounds(out)) return;
    }
  }
  // Uniform in the disc around the root (DSVP: radius = half the window diagonal), so targets
  // near the window's edge fall outside it and are recorded as beyond-window failures.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double r = disc_ * std::sqrt(rng().uniform01());
    const double a = rng().uniformReal(-M_PI, M_PI);
    const Vec3 p(root_position_.x() + r * std::cos(a), root_position_.y() + r * std::sin(a),
                 root_position_.z());
    adapter_->setPosition(out, p);
    adapter_->setYaw(out, rng().uniformReal(-M_PI, M_PI));
    if (si_->satisfiesBounds(out)) return;
  }
  // A disc mostly outside the space (a small world): the last sample clamped into the bounds.
  // Not OMPL's sampler, whose generator is not the planner's seed: the run stays reproducible.
  si_->enforceBounds(out);
}

bool ExplorationRRG::bridgeSample(Vec3* out) {
  const map::StateClassifier& c = classifier_->checker().classifier();
  const map::OccupancyMap& m = c.map();
  const map::RobotConfig& robot = c.robot();
  // Body height above the root's ground: the voxels a door's jambs and a wall occupy.
  const double z =
      root_position_.z() - robot.sensor_height + robot.ground_clearance + 0.5 * robot.body_height;
  // Midpoints near the graph, where a door the graph has not crossed lies: a uniform midpoint in
  // the window would meet a doorway once in tens of thousands of tries.
  for (int k = 0; k < kBridgeTries; ++k) {
    const Node* n =
        nodes_[static_cast<std::size_t>(rng().uniformInt(0, static_cast<int>(nodes_.size()) - 1))];
    const double r = kBridgeReach * std::sqrt(rng().uniform01());
    const double a = rng().uniformReal(-M_PI, M_PI);
    const double h = rng().uniformReal(-M_PI, M_PI);
    const Vec2 mid(n->position.x() + r * std::cos(a), n->position.y() + r * std::sin(a));
    const Vec2 half = 0.5 * kBridgeLength * Vec2(std::cos(h), std::sin(h));
    if (m.cellState(Vec3(mid.x(), mid.y(), z)) != CellState::kFree) continue;
    if (m.cellState(Vec3(mid.x() + half.x(), mid.y() + half.y(), z)) != CellState::kOccupied ||
        m.cellState(Vec3(mid.x() - half.x(), mid.y() - half.y(), z)) != CellState::kOccupied) {
      continue;
    }
    *out = Vec3(mid.x(), mid.y(), root_position_.z());
    return true;
  }
  return false;
}

ExplorationRRG::Node* ExplorationRRG::nearest(const Node& query) const {
  if (!pinned_) return nn_->nearest(const_cast<Node*>(&query));
  // The planar graph's distance is x/y: the spacing grid's exact nearest point (ties to the
  // oldest node, as a scan over every node), without GNAT's indirect distance calls or a scan
  // per sampling attempt, tens of thousands per solve in a saturated window.
  assert(spacing_grid_.size() == nodes_.size());
  return nodes_[spacing_grid_.nearest(query.position.head<2>())];
}

int ExplorationRRG::addNode(ob::State* state, int parent, const Vec3& position) {
  auto* n = new Node;
  n->state = state;
  n->index = static_cast<int>(nodes_.size());
  n->parent = parent;
  n->position = position;
  nodes_.push_back(n);
  if (pinned_) spacing_grid_.add(position.head<2>());
  nn_->add(n);
  if (parent >= 0) {
    n->neighbours.push_back(parent);
    nodes_[parent]->neighbours.push_back(n->index);
  }
  node_count_ = nodes_.size();
  return n->index;
}

void ExplorationRRG::recordFailure(const Vec3& position, PointLabel label, int parent,
                                   double fraction, const ob::State* like) {
  const ExpansionFailure record{position, label, parent, fraction};
  const std::size_t next = tree_.failures.size();
  const FailureCellFilter::Decision d =
      merge_failures_ && exploring()
          ? failure_cells_.offer(position.head<2>(), label, next)
          : FailureCellFilter::Decision{FailureCellFilter::Action::kAppend, next};
  switch (d.action) {
    case FailureCellFilter::Action::kDrop:
      return;
    case FailureCellFilter::Action::kReplace:
      // A fresh record may replace a carried one (carried records come first), never the reverse.
      if (tree_.failures[d.index].parent < 0 && parent >= 0) ++failure_count_;
      tree_.failures[d.index] = record;
      failure_yaw_[d.index] = adapter_->yaw(like);
      return;
    case FailureCellFilter::Action::kAppend:
      tree_.failures.push_back(record);
      failure_yaw_.push_back(adapter_->yaw(like));
      if (parent >= 0) ++failure_count_;
      return;
  }
}

ExplorationRRG::Extension ExplorationRRG::extend(ob::State* sample, ob::State* scratch) {
  Node query;
  query.state = sample;
  query.position = adapter_->position(sample);
  Node* near = nearest(query);
  if (pinned_) query.position.z() = near->position.z();
  const double d = nodeDistance(near, &query);
  const double min_ext = exploring() ? min_ext_ : 0.0;
  if (d < std::max(min_ext, 1e-9)) return Extension::kSkipped;
  // Steer: at most max_extension toward the sample with the space's own interpolation (in x, y
  // on the terrain for the planar exploration graph).
  si_->getStateSpace()->interpolate(near->state, sample, std::min(1.0, max_ext_ / d), scratch);
  Vec3 target = adapter_->position(scratch);
  if (pinned_) {
    target.z() = near->position.z();
    adapter_->setPosition(scratch, target);
  }
  if (exploring() && adapter_->planar() && !insideWindow(target)) {
    recordFailure(target, PointLabel::kBeyondWindow, near->index, 1.0, scratch);
    ++failed_attempts_;
    return Extension::kFailed;
  }
  // DSVP's minimum vertex spacing (exploration mode only, like the minimum extension: toward a
  // goal it would forbid the node that reaches the goal region), tested before the far more
  // expensive motion check: a target that would not become a node records nothing.
  if (exploring() && spacing_ > 0.0) {
    if (pinned_) {
      // The planar graph's distance is x/y: the grid's exact test, without a nearest-node scan.
      if (spacing_grid_.anyWithin(target.head<2>(), spacing_)) return Extension::kSkipped;
    } else {
      Node probe;
      probe.state = scratch;
      probe.position = target;
      if (nodeDistance(nearest(probe), &probe) < spacing_) return Extension::kSkipped;
    }
  }
  // A saturated window sends most attempts from the same boundary nodes in the same directions
  // into the same walls: a full-length extension from a node in a heading sector (2 degrees,
  // kDirectionBins per turn) in which an extension from it already failed is taken as failed
  // without a new motion check. The map does not change during solve(), and at DSVP's 1 m
  // extension a sector is 3.5 cm wide at its end, under a quarter of the classifier's motion
  // step (0.15 m); on the benchmarks' iterations the graph equals the one without this shortcut
  // (4-degree sectors already changed it). Its failure is already recorded. Only on the planar
  // terrain graph of R^2/R^3 spaces: an SE2 body check also depends on the heading.
  int direction = -1;
  if (pinned_ && adapter_->kind() != StateAdapter::Kind::kSE2 && d >= max_ext_) {
    const Vec3 step = target - near->position;
    const double a = std::atan2(step.y(), step.x());
    direction =
        std::min(kDirectionBins - 1, static_cast<int>((a + M_PI) / (2.0 * M_PI) * kDirectionBins));
    const auto& bits = near->failed_directions;
    if (!bits.empty() && ((bits[direction / 64] >> (direction % 64)) & 1U) != 0) {
      ++failed_attempts_;
      return Extension::kFailed;
    }
  }
  Vec3 reached = target;
  if (classifier_ != nullptr) {
    const map::MotionResult m = classifier_->classifyMotion(near->state, scratch);
    if (m.state != map::StateClass::kFree) {
      recordFailure(m.failure_point, labelOf(m.state), near->index, m.fraction, scratch);
      ++failed_attempts_;
      if (direction >= 0) {
        auto& bits = near->failed_directions;
        if (bits.empty()) bits.assign((kDirectionBins + 63) / 64, 0);
        bits[direction / 64] |= std::uint64_t{1} << (direction % 64);
      }
      return Extension::kFailed;
    }
    // The terrain decides the height of an exploration node; a goal-mode node stays the state
    // the space interpolated (the motion to it was validated).
    if (pinned_) {
      reached = m.last_valid;
      adapter_->setPosition(scratch, reached);
    }
  } else {
    std::pair<ob::State*, double> last_valid(nullptr, 0.0);
    if (!si_->checkMotion(near->state, scratch, last_valid)) {
      // A stock checker cannot tell why: every failure counts as occupied.
      const Vec3 p = near->position + last_valid.second * (target - near->position);
      recordFailure(p, PointLabel::kOccupied, near->index, last_valid.second, scratch);
      ++failed_attempts_;
      return Extension::kFailed;
    }
  }
  const int idx = addNode(si_->cloneState(scratch), near->index, reached);
  connectNeighbours(idx);
  ++new_nodes_;
  return Extension::kAdded;
}

void ExplorationRRG::orderTies(const Node* from, std::vector<Node*>& nbrs) const {
  // OMPL's GNAT returns neighbours by distance and those at equal distance by their address in
  // its storage, which differs from run to run. The nodes extended from one parent all lie at
  // exactly max_extension from it, so ties are common (230 in the first 30 s of wall time of a
  // garage run), and a seed joins the first neighbour it reaches: the garage's Graph Gain seed 2
  // gave three different graphs at iteration 907 in three runs of one binary. Equal distances
  // now go by node index. The list is sorted by distance, so only runs of ties are reordered.
  std::size_t first = 0;
  double d_first = nbrs.empty() ? 0.0 : nodeDistance(from, nbrs[0]);
  for (std::size_t i = 1; i <= nbrs.size(); ++i) {
    const double d = i < nbrs.size() ? nodeDistance(from, nbrs[i]) : 0.0;
    if (i < nbrs.size() && d == d_first) continue;
    if (i - first > 1) {
      std::sort(nbrs.begin() + static_cast<std::ptrdiff_t>(first),
                nbrs.begin() + static_cast<std::ptrdiff_t>(i),
                [](const Node* a, const Node* b) { return a->index < b->index; });
    }
    first = i;
    d_first = d;
  }
}

void ExplorationRRG::connectNeighbours(int idx) {
  // Goal mode's k-nearest connections are made when a solution is extracted (validatedPath).
  if (!exploring() && connection_radius_ <= 0.0) return;
  Node* n = nodes_[idx];
  std::vector<Node*>& nbrs = neighbour_scratch_;
  nbrs.clear();
  if (connection_radius_ > 0.0) {
    nn_->nearestR(n, connection_radius_, nbrs);
  } else if (exploring()) {
    // DSVP's fixed radius: 3 x max_extension (3 m).
    nn_->nearestR(n, kDsvpConnectionFactor * max_ext_, nbrs);
  }
  orderTies(n, nbrs);
  for (Node* m : nbrs) {
    if (m == n ||
        std::find(n->neighbours.begin(), n->neighbours.end(), m->index) != n->neighbours.end()) {
      continue;
    }
    if (!exploring()) {
      // Goal mode: validated only if a candidate solution path uses it (validatedPath).
      n->candidates.push_back(m->index);
      m->candidates.push_back(idx);
      continue;
    }
    // Both ends are nodes, each on its own ground: the graph is planar, and a node on a deck
    // and one on the floor below it are x/y neighbours that no motion joins.
    bool ok = false;
    if (classifier_ != nullptr) {
      ok = classifier_->classifyEdge(m->state, n->state).state == map::StateClass::kFree;
    } else {
      ok = si_->checkMotion(m->state, n->state);
    }
    if (!ok) continue;
    n->neighbours.push_back(m->index);
    m->neighbours.push_back(idx);
  }
}

void ExplorationRRG::addKNearestCandidates(int idx) {
  // PRM*'s k-nearest rule with the current graph size; +1 because the node finds itself.
  Node* n = nodes_[idx];
  const double d = static_cast<double>(si_->getStateDimension());
  const double k = std::ceil(M_E * (1.0 + 1.0 / d) * std::log(static_cast<double>(nodes_.size())));
  std::vector<Node*>& nbrs = neighbour_scratch_;
  nbrs.clear();
  nn_->nearestK(n, static_cast<std::size_t>(k) + 1, nbrs);
  orderTies(n, nbrs);
  const auto linked = [](const std::vector<int>& v, int j) {
    return std::find(v.begin(), v.end(), j) != v.end();
  };
  for (Node* m : nbrs) {
    if (m == n || linked(n->neighbours, m->index) || linked(n->candidates, m->index)) continue;
    n->candidates.push_back(m->index);
    m->candidates.push_back(idx);
  }
}

void ExplorationRRG::reuseSeeds() {
  // Closest seeds first, so that each can connect to the part of the graph rebuilt before it.
  std::vector<std::size_t> order(seeds_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (seeds_[a] - root_position_).head<2>().squaredNorm() <
           (seeds_[b] - root_position_).head<2>().squaredNorm();
  });
  const double radius =
      connection_radius_ > 0.0 ? connection_radius_ : kDsvpConnectionFactor * max_ext_;
  ob::State* candidate = si_->allocState();
  for (std::size_t k : order) {
    const Vec3& p = seeds_[k];
    if (!adapter_->planar() || !insideWindow(p)) continue;
    si_->copyState(candidate, nodes_[0]->state);
    adapter_->setPosition(candidate, p);
    if (!si_->isValid(candidate)) continue;
    Node probe;
    probe.state = candidate;
    probe.position = p;
    std::vector<Node*> nbrs;
    nn_->nearestR(&probe, radius, nbrs);
    orderTies(&probe, nbrs);
    // A seed where a node already stands (the robot stopped on a node of the previous graph,
    // which is now the root) would be a second node there, joined by a zero-length edge.
    if (std::any_of(nbrs.begin(), nbrs.end(),
                    [&p](const Node* m) { return (m->position - p).norm() < 1e-9; })) {
      continue;
    }
    for (Node* m : nbrs) {
      Vec3 reached = p;
      bool ok = false;
      if (classifier_ != nullptr) {
        const map::MotionResult r = classifier_->classifyMotion(m->state, candidate);
        ok = r.state == map::StateClass::kFree;
        reached = r.last_valid;
      } else {
        ok = si_->checkMotion(m->state, candidate);
      }
      if (!ok) continue;
      adapter_->setPosition(candidate, reached);
      const int idx = addNode(si_->cloneState(candidate), m->index, reached);
      connectNeighbours(idx);
      break;
    }
  }
  si_->freeState(candidate);
  seeds_.clear();
}

void ExplorationRRG::addCarriedVch() {
  // Exploration mode only: the window the rule prunes against exists there.
  if (exploring() && adapter_->planar()) {
    const VchWindow window{root_position_.head<2>(), window_half_x_, window_half_y_,
                           carried_vch_margin_};
    for (const VchPoint& p : pruneCarriedVch(carried_, window)) {
      recordFailure(p.position, p.label, -1, 0.0, nodes_[0]->state);
    }
  }
  carried_.clear();
}

}  // namespace gg::planners
