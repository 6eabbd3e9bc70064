// ExplorationRRG: the growth loop (solve), its stopping rules, the graph's shortest paths and
// the solution.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_rrg.h"

namespace gg::planners {

namespace ob = ompl::base;

std::vector<double> ExplorationRRG::shortestCosts(std::vector<int>* previous, bool with_candidates,
                                                  int stop_at) const {
  // Dijkstra over the graph from the root with edge length = edgeLength (the ranker's metric in
  // exploration mode); with_candidates adds goal mode's unvalidated connections; it stops once
  // node stop_at is settled (-1: never).
  std::vector<double> cost(nodes_.size(), std::numeric_limits<double>::infinity());
  previous->assign(nodes_.size(), -1);
  if (nodes_.empty()) return cost;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[0] = 0.0;
  open.emplace(0.0, 0);
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[i]) continue;
    if (i == stop_at) break;
    const auto relax = [&](int j) {
      const double nc = c + edgeLength(nodes_[i], nodes_[j]);
      if (nc < cost[j]) {
        cost[j] = nc;
        (*previous)[j] = i;
        open.emplace(nc, j);
      }
    };
    for (int j : nodes_[i]->neighbours) relax(j);
    if (with_candidates) {
      for (int j : nodes_[i]->candidates) relax(j);
    }
  }
  return cost;
}

bool ExplorationRRG::validateEdge(int a, int b) {
  Node* na = nodes_[a];
  Node* nb = nodes_[b];
  auto& ca = na->candidates;
  if (std::find(ca.begin(), ca.end(), b) == ca.end()) return true;  // validated already
  const bool ok = si_->checkMotion(na->state, nb->state);
  ca.erase(std::find(ca.begin(), ca.end(), b));
  auto& cb = nb->candidates;
  cb.erase(std::find(cb.begin(), cb.end(), a));
  if (ok) {
    na->neighbours.push_back(b);
    nb->neighbours.push_back(a);
  }
  return ok;
}

std::vector<int> ExplorationRRG::validatedPath(int target) {
  // Goal mode: the shortest path over validated and candidate edges, with its candidate edges
  // checked. If one is invalid, the shortest path over the validated edges (the tree's and the
  // ones just checked) is used: two Dijkstra searches at most, so the first solution costs
  // about what RRT's does.
  std::vector<int> chain, previous;
  if (connection_radius_ <= 0.0) {
    for (int v = target; v >= 0; v = nodes_[v]->parent) addKNearestCandidates(v);
  }
  shortestCosts(&previous, true, target);
  bool valid = true;
  for (int v = target; v >= 0; v = previous[v]) {
    chain.push_back(v);
    if (previous[v] >= 0 && !validateEdge(previous[v], v)) valid = false;
  }
  if (valid) return chain;
  shortestCosts(&previous, false, target);
  chain.clear();
  for (int v = target; v >= 0; v = previous[v]) chain.push_back(v);
  return chain;
}

void ExplorationRRG::rebuildTree() {
  const std::vector<double> cost = shortestCosts(&tree_.path_predecessor, false, -1);
  tree_.nodes.clear();
  tree_.edges.clear();
  tree_.root = 0;
  for (const Node* n : nodes_) {
    tree_.nodes.push_back({n->position, n->parent, cost[n->index]});
    for (int j : n->neighbours) {
      if (n->index < j) tree_.edges.emplace_back(n->index, j);
    }
  }
}

void ExplorationRRG::rank() {
  rebuildTree();
  scores_ = ranker_->scoreNodes(tree_);
  scored_nodes_ = nodes_.size();
}

void ExplorationRRG::startIteration(const ob::State* start) {
  ob::State* root = si_->cloneState(start);
  root_position_ = classifier_ != nullptr ? classifier_->checker().sensorPosition(root)
                                          : adapter_->position(root);
  HullDownsampling grid;
  if (exploring()) grid = ranker_->hullDownsampling().value_or(HullDownsampling());
  failure_cells_.reset(grid);
  if (pinned_) {
    spacing_grid_.reset(root_position_.head<2>(), Vec2(window_half_x_, window_half_y_), spacing_);
  }
  addNode(root, -1, root_position_);
  // Carried points first: a fresh failure may then replace one, never the reverse.
  addCarriedVch();
  reuseSeeds();
}

ob::PlannerStatus ExplorationRRG::solve(const ob::PlannerTerminationCondition& ptc) {
  stop_reason_ = StopReason::kNone;
  // Ensure that the problem has a start state before OMPL's checks throw on its absence.
  if (!pdef_ || pdef_->getStartStateCount() == 0) {
    OMPL_ERROR("%s: There is no start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  checkValidity();
  // Exploration mode scores nodes with the ranker: without one there is nothing to pick.
  if (exploring() && !ranker_) {
    OMPL_ERROR("%s: exploration mode needs a ranker (setRanker)", getName().c_str());
    return ob::PlannerStatus::ABORT;
  }
  // The map does not change during solve(): its motion checks share one memo of voxel states.
  std::optional<map::StateClassifier::MemoScope> memo;
  if (classifier_ != nullptr) memo.emplace(classifier_->checker().classifier());
  pinned_ = exploring() && classifier_ != nullptr && adapter_->planar();
  if (nodes_.empty()) {
    // A planner without a graph takes the problem definition's start as it is now: after a solve
    // that found its start invalid the input states would otherwise count that start as used,
    // and a new start added in its place (clearStartStates, addStartState) was never looked at,
    // so every later solve failed (default world, seed 1: the exploration stopped for good).
    pis_.restart();
    const ob::State* start = pis_.nextStart();
    if (start == nullptr) {
      OMPL_ERROR(
          "%s: There are no valid initial states (the start is in collision, untraversable "
          "or unobserved)",
          getName().c_str());
      return ob::PlannerStatus::INVALID_START;
    }
    startIteration(start);
  }
  if (!sampler_) sampler_ = si_->allocStateSampler();
  ob::Goal* goal = pdef_->getGoal().get();
  auto* sampleable = dynamic_cast<ob::GoalSampleableRegion*>(goal);

  ob::State* sample = si_->allocState();
  ob::State* scratch = si_->allocState();
  new_nodes_ = 0;
  bool positive_gain = false;
  int goal_node = -1;
  unsigned long attempts = 0, since_new_node = 0;
  stop_reason_ = StopReason::kTerminated;  // unless a rule below ends the growth first
  while (!ptc) {
    ++iterations_;
    ++attempts;
    if (exploring()) {
      if (new_nodes_ >= max_new_nodes_) {
        stop_reason_ = StopReason::kMaxNewNodes;
        break;
      }
      // DSVP stops early once enough nodes exist and one of them has positive gain; re-checked
      // whenever the graph has grown since the last check (one ranking per new node at most).
      if (new_nodes_ >= min_new_nodes_with_gain_ && scored_nodes_ != nodes_.size()) {
        rank();
        positive_gain = std::any_of(scores_.begin(), scores_.end(), [](double s) { return s > 0; });
        if (positive_gain) {
          stop_reason_ = StopReason::kPositiveGain;
          break;
        }
      }
      // A saturated graph: the window holds no room for another node.
      if (since_new_node >= saturation_attempts_) {
        stop_reason_ = StopReason::kSaturated;
        break;
      }
      // DSVP's guard against a tree that cannot grow any more.
      if (attempts > kDsvpAttemptGuardFactor * (nodes_.size() + 1)) {
        stop_reason_ = StopReason::kAttemptGuard;
        break;
      }
    }
    if (!exploring() && sampleable != nullptr && rng().uniform01() < goal_bias_ &&
        sampleable->canSample()) {
      sampleable->sampleGoal(sample);
    } else {
      sampleInWindow(sample);
    }
    if (extend(sample, scratch) != Extension::kAdded) {
      ++since_new_node;
      continue;
    }
    since_new_node = 0;
    if (!exploring() && goal->isSatisfied(nodes_.back()->state)) {
      goal_node = nodes_.back()->index;
      stop_reason_ = StopReason::kGoalReached;
      break;
    }
  }
  si_->freeState(sample);
  si_->freeState(scratch);
  // The final ranking: skipped when the last check already scored this graph, so the planner
  // overruns the termination condition by at most one ranking (plus this Dijkstra).
  if (exploring() && scored_nodes_ != nodes_.size()) {
    rank();
  } else {
    rebuildTree();
  }
  OMPL_INFORM("%s: %zu graph states, %zu failure records (%lu failed attempts)", getName().c_str(),
              nodes_.size(), tree_.failures.size(), failed_attempts_);

  // Choose the node the solution path leads to.
  int target = -1;
  bool exact = false;
  double difference = 0.0;
  if (exploring()) {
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
  solution_node_ = target;
  // Exploration mode: the path along the graph's shortest paths, the ones handed to the ranker.
  std::vector<int> chain;
  if (exploring()) {
    for (int v = target; v >= 0; v = tree_.path_predecessor[v]) chain.push_back(v);
  } else {
    chain = validatedPath(target);
    rebuildTree();  // with the edges the validation added
  }
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append(nodes_[*it]->state);
  pdef_->addSolutionPath(path, !exact, difference, getName());
  return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

}  // namespace gg::planners
