// ExplorationRRG: the growth loop (solve), one extension attempt, seed re-use and the solution.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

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
  sampler_->sampleUniform(out);
  if (!ranker_ || !adapter_->planar()) return;
  // Uniform in the disc around the root (DSVP: radius = half the window diagonal), so targets
  // near the window's edge fall outside it and are recorded as beyond-window failures.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double r = disc_ * std::sqrt(rng_.uniform01());
    const double a = rng_.uniformReal(-M_PI, M_PI);
    const Vec3 p(root_position_.x() + r * std::cos(a), root_position_.y() + r * std::sin(a),
                 root_position_.z());
    adapter_->setPosition(out, p);
    adapter_->setYaw(out, rng_.uniformReal(-M_PI, M_PI));
    if (si_->satisfiesBounds(out)) return;
  }
  sampler_->sampleUniform(out);
}

ExplorationRRG::Extension ExplorationRRG::extend(ob::State* sample, ob::State* scratch) {
  Node query;
  query.state = sample;
  query.position = adapter_->position(sample);
  Node* near = nn_->nearest(&query);
  const bool planar = adapter_->planar();
  if (planar) query.position.z() = near->position.z();
  const double d = positionDistance(near, &query);
  const double min_ext = ranker_ ? min_ext_ : 0.0;
  if (d < std::max(min_ext, 1e-9)) return Extension::kSkipped;
  // Steer: at most max_extension toward the sample (in x, y for planar spaces).
  si_->getStateSpace()->interpolate(near->state, sample, std::min(1.0, max_ext_ / d), scratch);
  Vec3 target = adapter_->position(scratch);
  if (planar) {
    target.z() = near->position.z();
    adapter_->setPosition(scratch, target);
  }
  if (ranker_ && planar && !insideWindow(target)) {
    recordFailure(target, PointLabel::kBeyondWindow, near->index, 1.0, scratch);
    return Extension::kFailed;
  }
  // DSVP's minimum vertex spacing (exploration mode only, like the minimum extension: toward a
  // goal it would forbid the node that reaches the goal region), tested before the far more
  // expensive motion check: a target that would not become a node records nothing.
  if (ranker_ && spacing_ > 0.0) {
    Node probe;
    probe.state = scratch;
    probe.position = target;
    if (positionDistance(nn_->nearest(&probe), &probe) < spacing_) return Extension::kSkipped;
  }
  Vec3 reached = target;
  if (classifier_ != nullptr) {
    const map::MotionResult m = classifier_->classifyMotion(near->state, scratch);
    if (m.state != map::StateClass::kFree) {
      recordFailure(m.failure_point, labelOf(m.state), near->index, m.fraction, scratch);
      return Extension::kFailed;
    }
    reached = m.last_valid;  // the terrain decides the height of the new node
  } else {
    std::pair<ob::State*, double> last_valid(nullptr, 0.0);
    if (!si_->checkMotion(near->state, scratch, last_valid)) {
      // A stock checker cannot tell why: every failure counts as occupied.
      const Vec3 p = near->position + last_valid.second * (target - near->position);
      recordFailure(p, PointLabel::kOccupied, near->index, last_valid.second, scratch);
      return Extension::kFailed;
    }
  }
  adapter_->setPosition(scratch, reached);
  ob::State* s = si_->cloneState(scratch);
  const int idx = addNode(s, near->index, reached);
  connectNeighbours(idx);
  ++new_nodes_;
  return Extension::kAdded;
}

void ExplorationRRG::connectNeighbours(int idx) {
  Node* n = nodes_[idx];
  std::vector<Node*> nbrs;
  nn_->nearestR(n, radius_, nbrs);
  for (Node* m : nbrs) {
    if (m == n ||
        std::find(n->neighbours.begin(), n->neighbours.end(), m->index) != n->neighbours.end()) {
      continue;
    }
    const bool ok =
        classifier_ != nullptr
            ? classifier_->classifyMotion(m->state, n->state).state == map::StateClass::kFree
            : si_->checkMotion(m->state, n->state);
    if (!ok) continue;
    n->neighbours.push_back(m->index);
    m->neighbours.push_back(idx);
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
    nn_->nearestR(&probe, radius_, nbrs);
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

ob::PlannerStatus ExplorationRRG::solve(const ob::PlannerTerminationCondition& ptc) {
  // Ensure that the problem has a start state before OMPL's checks throw on its absence.
  if (!pdef_ || pdef_->getStartStateCount() == 0) {
    OMPL_ERROR("%s: There is no start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  checkValidity();
  if (nodes_.empty()) {
    const ob::State* start = pis_.nextStart();
    if (start == nullptr) {
      OMPL_ERROR(
          "%s: There are no valid initial states (the start is in collision, untraversable "
          "or unobserved)",
          getName().c_str());
      return ob::PlannerStatus::INVALID_START;
    }
    ob::State* root = si_->cloneState(start);
    root_position_ = classifier_ != nullptr ? classifier_->checker().sensorPosition(root)
                                            : adapter_->position(root);
    addNode(root, -1, root_position_);
    reuseSeeds();
  }
  if (!sampler_) sampler_ = si_->allocStateSampler();
  ob::Goal* goal = pdef_->getGoal().get();
  auto* sampleable = dynamic_cast<ob::GoalSampleableRegion*>(goal);

  ob::State* sample = si_->allocState();
  ob::State* scratch = si_->allocState();
  new_nodes_ = 0;
  bool checked_gain = false, positive_gain = false;
  int goal_node = -1;
  unsigned long attempts = 0;
  while (!ptc) {
    ++iterations_;
    ++attempts;
    if (ranker_) {
      if (new_nodes_ >= max_new_nodes_) break;
      // DSVP stops early once enough nodes exist and one of them has positive gain.
      if (!checked_gain && new_nodes_ >= min_new_nodes_with_gain_) {
        checked_gain = true;
        rebuildTree();
        scores_ = ranker_->scoreNodes(tree_);
        positive_gain = std::any_of(scores_.begin(), scores_.end(), [](double s) { return s > 0; });
        if (positive_gain) break;
      }
      // DSVP's guard against a tree that cannot grow any more.
      if (attempts > 1000 * (nodes_.size() + 1)) break;
    }
    if (!ranker_ && sampleable != nullptr && rng_.uniform01() < goal_bias_ &&
        sampleable->canSample()) {
      sampleable->sampleGoal(sample);
    } else {
      sampleInWindow(sample);
    }
    if (extend(sample, scratch) == Extension::kAdded && !ranker_ &&
        goal->isSatisfied(nodes_.back()->state)) {
      goal_node = nodes_.back()->index;
      break;
    }
  }
  si_->freeState(sample);
  si_->freeState(scratch);
  rebuildTree();
  if (ranker_ && !positive_gain) scores_ = ranker_->scoreNodes(tree_);
  OMPL_INFORM("%s: %zu graph states, %zu expansion failures", getName().c_str(), nodes_.size(),
              tree_.failures.size());

  // Choose the node the solution path leads to.
  int target = -1;
  bool exact = false;
  double difference = 0.0;
  if (ranker_) {
    if (scores_.size() != nodes_.size()) {
      OMPL_ERROR("%s: the ranker returned %zu scores for %zu nodes", getName().c_str(),
                 scores_.size(), nodes_.size());
      return ob::PlannerStatus::CRASH;
    }
    if (nodes_.size() > 1) {
      target =
          static_cast<int>(std::max_element(scores_.begin() + 1, scores_.end()) - scores_.begin());
      exact = scores_[target] > 0.0;
    }
  } else if (goal_node >= 0) {
    target = goal_node;
    exact = true;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < nodes_.size(); ++i) {
      double dist = 0.0;
      goal->isSatisfied(nodes_[i]->state, &dist);
      if (dist < best) {
        best = dist;
        target = static_cast<int>(i);
      }
    }
    difference = best;
  }
  if (target < 0) return ob::PlannerStatus::TIMEOUT;
  // rebuildTree() above left the shortest-path predecessors of the final graph.
  std::vector<int> chain;
  for (int v = target; v >= 0; v = predecessor_[v]) chain.push_back(v);
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append(nodes_[*it]->state);
  pdef_->addSolutionPath(path, !exact, difference, getName());
  return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

}  // namespace gg::planners
