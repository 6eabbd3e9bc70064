#include "gg/planners/exploration_rrg.h"

#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include <ompl/base/PlannerData.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>

#include "gg/planners/classifying_motion_validator.h"

namespace gg::planners {

namespace ob = ompl::base;

namespace {

// Throws the clear message setParam and setup() report for an invalid parameter value.
void require(bool ok, const std::string& name, double value, const char* rule) {
  if (!ok) {
    throw ompl::Exception("ExplorationRRG: parameter " + name + " = " + std::to_string(value) +
                          " " + rule);
  }
}

}  // namespace

ExplorationRRG::ExplorationRRG(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "ExplorationRRG") {
  specs_.approximateSolutions = true;
  specs_.directed = false;
  specs_.multithreaded = false;
  specs_.optimizingPaths = false;

  declareParam<double>("window_half_x", this, &ExplorationRRG::setWindowHalfX,
                       &ExplorationRRG::getWindowHalfX, "0.5:0.5:100.");
  declareParam<double>("window_half_y", this, &ExplorationRRG::setWindowHalfY,
                       &ExplorationRRG::getWindowHalfY, "0.5:0.5:100.");
  declareParam<double>("min_extension", this, &ExplorationRRG::setMinExtension,
                       &ExplorationRRG::getMinExtension, "0.:0.1:10.");
  declareParam<double>("max_extension", this, &ExplorationRRG::setMaxExtension,
                       &ExplorationRRG::getMaxExtension, "0.:0.1:10.");
  declareParam<double>("connection_radius", this, &ExplorationRRG::setConnectionRadius,
                       &ExplorationRRG::getConnectionRadius, "0.:0.5:20.");
  declareParam<double>("min_vertex_spacing", this, &ExplorationRRG::setMinVertexSpacing,
                       &ExplorationRRG::getMinVertexSpacing, "0.:0.1:5.");
  declareParam<unsigned>("max_new_nodes", this, &ExplorationRRG::setMaxNewNodes,
                         &ExplorationRRG::getMaxNewNodes, "1:10:5000");
  declareParam<unsigned>("min_new_nodes_with_gain", this, &ExplorationRRG::setMinNewNodesWithGain,
                         &ExplorationRRG::getMinNewNodesWithGain, "1:10:5000");
  declareParam<double>("goal_bias", this, &ExplorationRRG::setGoalBias,
                       &ExplorationRRG::getGoalBias, "0.:.05:1.");
  declareParam<double>("sample_radius", this, &ExplorationRRG::setSampleRadius,
                       &ExplorationRRG::getSampleRadius, "0.:1.:100.");

  // Read from another thread by Benchmark's progress sampling, hence atomics.
  addPlannerProgressProperty("iterations INTEGER",
                             [this] { return std::to_string(iterations_.load()); });
  addPlannerProgressProperty("graph states INTEGER",
                             [this] { return std::to_string(node_count_.load()); });
  addPlannerProgressProperty("expansion failures INTEGER",
                             [this] { return std::to_string(failure_count_.load()); });
}

ExplorationRRG::~ExplorationRRG() { freeMemory(); }

void ExplorationRRG::setWindowHalfX(double v) {
  require(std::isfinite(v) && v > 0.0, "window_half_x", v, "must be finite and > 0");
  window_half_x_ = v;
}
void ExplorationRRG::setWindowHalfY(double v) {
  require(std::isfinite(v) && v > 0.0, "window_half_y", v, "must be finite and > 0");
  window_half_y_ = v;
}
void ExplorationRRG::setMinExtension(double v) {
  require(std::isfinite(v) && v >= 0.0, "min_extension", v, "must be finite and >= 0 (0: auto)");
  min_extension_ = v;
}
void ExplorationRRG::setMaxExtension(double v) {
  require(std::isfinite(v) && v >= 0.0, "max_extension", v, "must be finite and >= 0 (0: auto)");
  max_extension_ = v;
}
void ExplorationRRG::setConnectionRadius(double v) {
  require(std::isfinite(v) && v >= 0.0, "connection_radius", v,
          "must be finite and >= 0 (0: auto)");
  connection_radius_ = v;
}
void ExplorationRRG::setMinVertexSpacing(double v) {
  require(std::isfinite(v) && v >= 0.0, "min_vertex_spacing", v,
          "must be finite and >= 0 (0: auto)");
  min_vertex_spacing_ = v;
}
void ExplorationRRG::setMaxNewNodes(unsigned v) {
  require(v >= 1, "max_new_nodes", v, "must be >= 1");
  max_new_nodes_ = v;
}
void ExplorationRRG::setMinNewNodesWithGain(unsigned v) {
  require(v >= 1, "min_new_nodes_with_gain", v, "must be >= 1");
  min_new_nodes_with_gain_ = v;
}
void ExplorationRRG::setGoalBias(double v) {
  require(std::isfinite(v) && v >= 0.0 && v <= 1.0, "goal_bias", v, "must be in [0, 1]");
  goal_bias_ = v;
}
void ExplorationRRG::setSampleRadius(double v) {
  require(std::isfinite(v) && v >= 0.0, "sample_radius", v, "must be finite and >= 0 (0: auto)");
  sample_radius_ = v;
}

void ExplorationRRG::validateParameters() const {
  if (max_extension_ > 0.0 && min_extension_ > max_extension_) {
    throw ompl::Exception("ExplorationRRG: min_extension (" + std::to_string(min_extension_) +
                          ") exceeds max_extension (" + std::to_string(max_extension_) + ")");
  }
  if (min_new_nodes_with_gain_ > max_new_nodes_) {
    throw ompl::Exception("ExplorationRRG: min_new_nodes_with_gain exceeds max_new_nodes");
  }
}

void ExplorationRRG::setup() {
  Planner::setup();
  validateParameters();
  adapter_.emplace(*si_->getStateSpace());
  classifier_ = dynamic_cast<const ClassifyingMotionValidator*>(si_->getMotionValidator().get());
  // With graphgain's map classifier the defaults are DSVP's (metres); otherwise OMPL's
  // SelfConfig picks a range from the space extent, as RRT does.
  const bool map_mode = classifier_ != nullptr;
  max_ext_ = max_extension_;
  if (max_ext_ <= 0.0 && map_mode) max_ext_ = 1.0;
  ompl::tools::SelfConfig sc(si_, getName());
  sc.configurePlannerRange(max_ext_);
  min_ext_ = min_extension_ > 0.0 ? min_extension_ : (map_mode ? 0.8 : 0.0);
  min_ext_ = std::min(min_ext_, max_ext_);
  radius_ = connection_radius_ > 0.0 ? connection_radius_ : (map_mode ? 3.0 : 3.0 * max_ext_);
  spacing_ = min_vertex_spacing_ > 0.0 ? min_vertex_spacing_ : (map_mode ? 0.8 : 0.0);
  disc_ = sample_radius_ > 0.0 ? sample_radius_ : std::hypot(window_half_x_, window_half_y_);
  if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node*>(this));
  nn_->setDistanceFunction([this](const Node* a, const Node* b) { return positionDistance(a, b); });
}

double ExplorationRRG::positionDistance(const Node* a, const Node* b) const {
  if (adapter_ && adapter_->planar()) return (a->position - b->position).head<2>().norm();
  return si_->distance(a->state, b->state);
}

void ExplorationRRG::freeMemory() {
  for (Node* n : nodes_) {
    if (n->state != nullptr) si_->freeState(n->state);
    delete n;
  }
  nodes_.clear();
  for (ob::State* s : failure_states_) si_->freeState(s);
  failure_states_.clear();
}

void ExplorationRRG::clear() {
  Planner::clear();
  freeMemory();
  if (nn_) nn_->clear();
  sampler_.reset();
  tree_ = ExplorationTree();
  predecessor_.clear();
  scores_.clear();
  seeds_.clear();
  iterations_ = 0;
  failure_count_ = 0;
  node_count_ = 0;
  new_nodes_ = 0;
  for (auto& c : failures_by_label_) c = 0;
}

int ExplorationRRG::addNode(ob::State* state, int parent, const Vec3& position) {
  auto* n = new Node;
  n->state = state;
  n->index = static_cast<int>(nodes_.size());
  n->parent = parent;
  n->position = position;
  nodes_.push_back(n);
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
  ob::State* s = si_->cloneState(like);
  adapter_->setPosition(s, position);
  failure_states_.push_back(s);
  tree_.failures.push_back({position, label, parent, fraction});
  ++failures_by_label_[static_cast<int>(label)];
  ++failure_count_;
}

std::vector<double> ExplorationRRG::shortestCosts(std::vector<int>* previous) const {
  // Dijkstra over the graph from the root with edge length = positionDistance.
  std::vector<double> cost(nodes_.size(), std::numeric_limits<double>::infinity());
  if (previous != nullptr) previous->assign(nodes_.size(), -1);
  if (nodes_.empty()) return cost;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[0] = 0.0;
  open.emplace(0.0, 0);
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[i]) continue;
    for (int j : nodes_[i]->neighbours) {
      const double nc = c + positionDistance(nodes_[i], nodes_[j]);
      if (nc < cost[j]) {
        cost[j] = nc;
        if (previous != nullptr) (*previous)[j] = i;
        open.emplace(nc, j);
      }
    }
  }
  return cost;
}

void ExplorationRRG::rebuildTree() {
  const std::vector<double> cost = shortestCosts(&predecessor_);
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

void ExplorationRRG::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  for (const Node* n : nodes_) {
    if (n->index == 0) {
      data.addStartVertex(ob::PlannerDataVertex(n->state, kNodeTag));
    } else {
      data.addVertex(ob::PlannerDataVertex(n->state, kNodeTag));
    }
  }
  // The graph is undirected: every edge is exported in both directions.
  for (const Node* n : nodes_) {
    for (int j : n->neighbours) {
      data.addEdge(ob::PlannerDataVertex(n->state, kNodeTag),
                   ob::PlannerDataVertex(nodes_[j]->state, kNodeTag));
    }
  }
  for (std::size_t i = 0; i < failure_states_.size(); ++i) {
    data.addVertex(
        ob::PlannerDataVertex(failure_states_[i], static_cast<int>(tree_.failures[i].label)));
  }
  data.properties["graph states INTEGER"] = std::to_string(nodes_.size());
  data.properties["expansion failures INTEGER"] = std::to_string(failure_states_.size());
  data.properties["occupied failures INTEGER"] = std::to_string(failures_by_label_[1]);
  data.properties["unknown failures INTEGER"] = std::to_string(failures_by_label_[2]);
  data.properties["beyond window failures INTEGER"] = std::to_string(failures_by_label_[3]);
}

ob::PlannerPtr allocExplorationRRG(const ob::SpaceInformationPtr& si) {
  return std::make_shared<ExplorationRRG>(si);
}

}  // namespace gg::planners
