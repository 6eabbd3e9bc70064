#ifndef GG_PLANNERS_EXPLORATION_RRG_H_
#define GG_PLANNERS_EXPLORATION_RRG_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "gg/common/exploration_tree.h"
#include "gg/planners/state_adapter.h"
#include "gg/planners/viewpoint_ranker.h"

namespace gg::planners {

class ClassifyingMotionValidator;

/// Tags of the PlannerData vertices ExplorationRRG exports: graph nodes have tag 0, expansion
/// failures 1 + their PointLabel minus 1, i.e. occupied 1, unknown 2, beyond window 3.
enum PlannerDataTag : int {
  kNodeTag = 0,
  kOccupiedFailureTag = 1,
  kUnknownFailureTag = 2,
  kBeyondWindowFailureTag = 3
};

/// @anchor gExplorationRRG
/// @par Short description
/// A sliding-window rapidly-exploring random graph (DSVP's local stage) that records every
/// expansion failure. Samples are drawn in a disc around the root (radius = half the window's
/// diagonal, as DSVP), the nearest node is extended by min_extension..max_extension toward the
/// sample, and the attempt is classified along the motion: success adds a node (with RRG edges
/// to valid neighbours within the connection radius), a collision or untraversable terrain is an
/// occupied failure, entering unobserved space an unknown (frontier) failure, a target outside
/// the window a beyond-window failure. The failures plus the nodes are what the Graph Gain hull
/// wraps. With a ViewpointRanker the planner stops at its node budget (DSVP: 200 new nodes, or
/// 120 once a node with positive gain exists) and returns the path to the best-scored node
/// (exact when its score is positive). Without one it is an RRG toward the problem's goal.
/// Failure-aware classification needs MapValidityChecker + ClassifyingMotionValidator (see
/// installClassifier); with stock OMPL checkers every failed motion counts as occupied.
/// @par External documentation
/// H. Zhu et al., DSVP: Dual-Stage Viewpoint Planner for Rapid Exploration by Dynamic
/// Expansion, IROS 2021; the Graph Gain paper (../shared/paper).
class ExplorationRRG : public ompl::base::Planner {
 public:
  explicit ExplorationRRG(const ompl::base::SpaceInformationPtr& si);
  ~ExplorationRRG() override;

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// The ranker that scores nodes; nullptr turns the planner into a goal-directed RRG.
  void setRanker(ViewpointRankerPtr ranker) { ranker_ = std::move(ranker); }
  const ViewpointRankerPtr& getRanker() const { return ranker_; }

  /// Nodes of a previous iteration's graph (DSVP's dynamic expansion). At the next solve() the
  /// seeds inside the new window whose state is still valid and that connect to the graph by a
  /// valid motion within the connection radius are kept; the rest are dropped.
  void setSeedNodes(std::vector<Vec3> positions) { seeds_ = std::move(positions); }

  /// Seeds the planner's own random generator (sampling in the window); with a fixed seed the
  /// exploration mode is deterministic (same graph, same failures).
  void setSeed(std::uint32_t seed) { rng_.setLocalSeed(seed); }

  /// The graph and failure records of the last solve() (empty before any).
  const ExplorationTree& getExplorationTree() const { return tree_; }
  /// Scores of the last ranking, one per node (empty without a ranker).
  const std::vector<double>& getNodeScores() const { return scores_; }

  /// @name Parameters (declared with declareParam; names are the YAML keys)
  /// Setters throw ompl::Exception on a non-finite or out-of-range value.
  /// @{
  void setWindowHalfX(double v);
  double getWindowHalfX() const { return window_half_x_; }
  void setWindowHalfY(double v);
  double getWindowHalfY() const { return window_half_y_; }
  void setMinExtension(double v);
  double getMinExtension() const { return min_extension_; }
  void setMaxExtension(double v);
  double getMaxExtension() const { return max_extension_; }
  void setConnectionRadius(double v);
  double getConnectionRadius() const { return connection_radius_; }
  void setMinVertexSpacing(double v);
  double getMinVertexSpacing() const { return min_vertex_spacing_; }
  void setMaxNewNodes(unsigned v);
  unsigned getMaxNewNodes() const { return max_new_nodes_; }
  void setMinNewNodesWithGain(unsigned v);
  unsigned getMinNewNodesWithGain() const { return min_new_nodes_with_gain_; }
  void setGoalBias(double v);
  double getGoalBias() const { return goal_bias_; }
  void setSampleRadius(double v);
  double getSampleRadius() const { return sample_radius_; }
  /// @}

 protected:
  /// A graph node: the OMPL state, its tree parent and graph neighbours.
  struct Node {
    ompl::base::State* state = nullptr;
    int index = 0;
    int parent = -1;
    Vec3 position = Vec3::Zero();
    std::vector<int> neighbours;
  };
  enum class Extension { kAdded, kFailed, kSkipped };

  void freeMemory();
  int addNode(ompl::base::State* state, int parent, const Vec3& position);
  void connectNeighbours(int node);
  Extension extend(ompl::base::State* sample, ompl::base::State* scratch);
  void recordFailure(const Vec3& position, PointLabel label, int parent, double fraction,
                     const ompl::base::State* like);
  void reuseSeeds();
  bool insideWindow(const Vec3& p) const;
  void sampleInWindow(ompl::base::State* out);
  std::vector<double> shortestCosts(std::vector<int>* previous) const;
  void rebuildTree();
  double positionDistance(const Node* a, const Node* b) const;
  void validateParameters() const;

  ompl::base::StateSamplerPtr sampler_;
  std::shared_ptr<ompl::NearestNeighbors<Node*>> nn_;
  std::vector<Node*> nodes_;
  std::vector<ompl::base::State*> failure_states_;
  ExplorationTree tree_;
  std::vector<int> predecessor_;  // shortest-path predecessor of each node (rebuildTree)
  std::vector<double> scores_;
  std::vector<Vec3> seeds_;
  ViewpointRankerPtr ranker_;
  std::optional<StateAdapter> adapter_;
  const ClassifyingMotionValidator* classifier_ = nullptr;
  ompl::RNG rng_;
  Vec3 root_position_ = Vec3::Zero();

  double window_half_x_ = 15.0;
  double window_half_y_ = 15.0;
  double min_extension_ = 0.0;        // 0: SelfConfig (DSVP 0.8 with a map classifier)
  double max_extension_ = 0.0;        // 0: SelfConfig (DSVP 1.0 with a map classifier)
  double connection_radius_ = 0.0;    // 0: 3 x max_extension (DSVP 3 m)
  double min_vertex_spacing_ = -1.0;  // < 0: 0.8 x min_extension... resolved in setup()
  unsigned max_new_nodes_ = 200;
  unsigned min_new_nodes_with_gain_ = 120;
  double goal_bias_ = 0.05;
  double sample_radius_ = 0.0;  // 0: half the window diagonal

  // Resolved values used by solve().
  double min_ext_ = 0.0, max_ext_ = 0.0, radius_ = 0.0, spacing_ = 0.0, disc_ = 0.0;

  std::atomic<unsigned long> iterations_{0};
  std::atomic<unsigned long> failure_count_{0};
  std::atomic<unsigned long> node_count_{0};
  unsigned long new_nodes_ = 0;
  unsigned long failures_by_label_[4] = {0, 0, 0, 0};
};

/// Allocator for Benchmark::addPlannerAllocator and SimpleSetup::setPlannerAllocator.
ompl::base::PlannerPtr allocExplorationRRG(const ompl::base::SpaceInformationPtr& si);

}  // namespace gg::planners

#endif  // GG_PLANNERS_EXPLORATION_RRG_H_
