#include "gg/planners/exploration_rrg.h"

#include <cmath>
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
  declareParam<double>("bridge_bias", this, &ExplorationRRG::setBridgeBias,
                       &ExplorationRRG::getBridgeBias, "0.:.05:1.");
  declareParam<unsigned>("saturation_attempts", this, &ExplorationRRG::setSaturationAttempts,
                         &ExplorationRRG::getSaturationAttempts, "1:100:100000");
  declareParam<bool>("merge_failures", this, &ExplorationRRG::setMergeFailures,
                     &ExplorationRRG::getMergeFailures, "0,1");
  declareParam<double>("carried_vch_margin", this, &ExplorationRRG::setCarriedVchMargin,
                       &ExplorationRRG::getCarriedVchMargin, "0.:0.5:20.");
  declareParam<std::string>("mode", this, &ExplorationRRG::setModeName,
                            &ExplorationRRG::getModeName, "goal,exploration");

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

void ExplorationRRG::setBridgeBias(double v) {
  require(std::isfinite(v) && v >= 0.0 && v <= 1.0, "bridge_bias", v, "must be in [0, 1]");
  bridge_bias_ = v;
}

void ExplorationRRG::setSaturationAttempts(unsigned v) {
  require(v >= 1, "saturation_attempts", v, "must be >= 1");
  saturation_attempts_ = v;
}
void ExplorationRRG::setCarriedVchMargin(double v) {
  require(std::isfinite(v) && v >= 0.0, "carried_vch_margin", v, "must be finite and >= 0");
  carried_vch_margin_ = v;
}

void ExplorationRRG::setModeName(const std::string& name) {
  if (name == "goal") {
    mode_ = Mode::kGoal;
  } else if (name == "exploration") {
    mode_ = Mode::kExploration;
  } else {
    throw ompl::Exception("ExplorationRRG: parameter mode = '" + name +
                          "' must be goal or exploration");
  }
}

std::string ExplorationRRG::getModeName() const {
  return mode_ == Mode::kExploration ? "exploration" : "goal";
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

ompl::RNG& ExplorationRRG::rng() {
  if (!rng_) rng_.emplace();
  return *rng_;
}

void ExplorationRRG::setup() {
  Planner::setup();
  rng();  // OMPL's global seed is drawn here, in setup order, as a stock planner's at construction
  validateParameters();
  adapter_.emplace(*si_->getStateSpace());
  classifier_ = dynamic_cast<const ClassifyingMotionValidator*>(si_->getMotionValidator().get());
  // With graphgain's map classifier the defaults are DSVP's (metres); otherwise OMPL's
  // SelfConfig picks a range from the space extent, as RRT does.
  const bool map_mode = classifier_ != nullptr;
  max_ext_ = max_extension_;
  if (max_ext_ <= 0.0 && map_mode) max_ext_ = kDsvpMaxExtension;
  ompl::tools::SelfConfig sc(si_, getName());
  sc.configurePlannerRange(max_ext_);
  min_ext_ = min_extension_ > 0.0 ? min_extension_ : (map_mode ? kDsvpMinExtension : 0.0);
  min_ext_ = std::min(min_ext_, max_ext_);
  spacing_ =
      min_vertex_spacing_ > 0.0 ? min_vertex_spacing_ : (map_mode ? kDsvpMinVertexSpacing : 0.0);
  disc_ = sample_radius_ > 0.0 ? sample_radius_ : std::hypot(window_half_x_, window_half_y_);
  if (!nn_) nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Node*>(this));
  nn_->setDistanceFunction([this](const Node* a, const Node* b) { return nodeDistance(a, b); });
}

double ExplorationRRG::nodeDistance(const Node* a, const Node* b) const {
  // The planar graph of exploration mode measures x, y only (the terrain sets the height).
  if (pinned_) return (a->position - b->position).head<2>().norm();
  return si_->distance(a->state, b->state);
}

double ExplorationRRG::edgeLength(const Node* a, const Node* b) const {
  // Exploration mode: the ranker's metric (3-D distance of the positions); goal mode: the state
  // space's metric, which the goal's distance also uses.
  if (exploring()) return (a->position - b->position).norm();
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
  failure_yaw_.clear();
}

void ExplorationRRG::clearGraph() {
  freeMemory();
  if (nn_) nn_->clear();
  tree_ = ExplorationTree();
  scores_.clear();
  scored_nodes_ = 0;
  solution_node_ = -1;
  iterations_ = 0;
  failure_count_ = 0;
  node_count_ = 0;
  failed_attempts_ = 0;
  new_nodes_ = 0;
}

const char* ExplorationRRG::toString(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kTerminated:
      return "terminated";
    case StopReason::kMaxNewNodes:
      return "max_new_nodes";
    case StopReason::kPositiveGain:
      return "positive_gain";
    case StopReason::kSaturated:
      return "saturated";
    case StopReason::kAttemptGuard:
      return "attempt_guard";
    case StopReason::kGoalReached:
      return "goal_reached";
  }
  return "unknown";
}

void ExplorationRRG::clear() {
  Planner::clear();
  stop_reason_ = StopReason::kNone;
  clearGraph();
  sampler_.reset();
  seeds_.clear();
  carried_.clear();
}

std::vector<VchPoint> ExplorationRRG::getVch() const {
  std::vector<VchPoint> points;
  points.reserve(nodes_.size() + tree_.failures.size());
  for (const Node* n : nodes_) points.push_back({n->position, PointLabel::kSuccessful});
  for (const ExpansionFailure& f : tree_.failures) points.push_back({f.position, f.label});
  return points;
}

void ExplorationRRG::carryOver() {
  std::vector<Vec3> seeds;
  seeds.reserve(nodes_.size());
  for (const Node* n : nodes_) seeds.push_back(n->position);
  std::vector<VchPoint> vch = getVch();
  clearGraph();
  pis_.restart();  // the next solve() takes the (new) start of the problem definition again
  seeds_ = std::move(seeds);
  carried_ = std::move(vch);
}

void ExplorationRRG::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  for (const Node* n : nodes_) {
    if (n->index == 0) {
      data.addStartVertex(ob::PlannerDataVertex(n->state, kNodeTag));
    } else if (n->index == solution_node_) {
      data.addGoalVertex(ob::PlannerDataVertex(n->state, kNodeTag));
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
  std::size_t by_label[4] = {0, 0, 0, 0}, carried = 0;
  while (failure_states_.size() < tree_.failures.size()) {
    failure_states_.push_back(si_->allocState());
  }
  for (std::size_t i = 0; i < tree_.failures.size(); ++i) {
    const ExpansionFailure& f = tree_.failures[i];
    // A record's state: the root's state at the failure's position and heading.
    si_->copyState(failure_states_[i], nodes_[0]->state);
    adapter_->setPosition(failure_states_[i], f.position);
    adapter_->setYaw(failure_states_[i], failure_yaw_[i]);
    const int label = static_cast<int>(f.label) & 3;
    if (f.parent < 0) {
      ++carried;
      data.addVertex(ob::PlannerDataVertex(failure_states_[i], kCarriedTagOffset + label));
    } else {
      ++by_label[label];
      data.addVertex(ob::PlannerDataVertex(failure_states_[i], label));
    }
  }
  data.properties["graph states INTEGER"] = std::to_string(nodes_.size());
  data.properties["expansion failures INTEGER"] =
      std::to_string(by_label[1] + by_label[2] + by_label[3]);
  data.properties["occupied failures INTEGER"] = std::to_string(by_label[1]);
  data.properties["unknown failures INTEGER"] = std::to_string(by_label[2]);
  data.properties["beyond window failures INTEGER"] = std::to_string(by_label[3]);
  data.properties["failed attempts INTEGER"] = std::to_string(failed_attempts_);
  data.properties["carried vch points INTEGER"] = std::to_string(carried);
}

ob::PlannerPtr allocExplorationRRG(const ob::SpaceInformationPtr& si) {
  return std::make_shared<ExplorationRRG>(si);
}

}  // namespace gg::planners
