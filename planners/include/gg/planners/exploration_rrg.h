#ifndef GG_PLANNERS_EXPLORATION_RRG_H_
#define GG_PLANNERS_EXPLORATION_RRG_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "gg/common/exploration_tree.h"
#include "gg/planners/support/failure_cell_filter.h"
#include "gg/planners/support/node_grid.h"
#include "gg/planners/support/state_adapter.h"
#include "gg/planners/support/vch_pruning.h"
#include "gg/planners/viewpoint_ranker.h"

namespace gg::planners {

class ClassifyingMotionValidator;

/// Tags of the PlannerData vertices ExplorationRRG exports: graph nodes have tag 0, expansion
/// failures of this solve() their PointLabel value (occupied 1, unknown 2, beyond window 3), and
/// V_ch points carried over from an earlier iteration kCarriedTagOffset + their label (4..7).
enum PlannerDataTag : int {
  kNodeTag = 0,
  kOccupiedFailureTag = 1,
  kUnknownFailureTag = 2,
  kBeyondWindowFailureTag = 3,
  kCarriedTagOffset = 4
};

/// @name DSVP's local-stage constants
/// The values of DSVP's released local planner (H. Zhu et al., IROS 2021; its
/// `drrt_planner` launch parameters), used where a parameter is 0 (auto) and the map classifier
/// is installed, and as DSVP's fixed rules.
/// @{
/// Minimum extension length (m): a nearer sample is not extended toward.
inline constexpr double kDsvpMinExtension = 0.8;
/// Maximum extension length (m): the steering step.
inline constexpr double kDsvpMaxExtension = 1.0;
/// Minimum distance between graph nodes (m).
inline constexpr double kDsvpMinVertexSpacing = 0.8;
/// Connection radius as a multiple of the maximum extension (DSVP: 3 m at 1 m extensions).
inline constexpr double kDsvpConnectionFactor = 3.0;
/// Growth stops after kDsvpAttemptGuardFactor x (nodes + 1) extension attempts: DSVP's guard
/// against a graph that cannot grow any more.
inline constexpr unsigned long kDsvpAttemptGuardFactor = 1000;
/// The bridge test's segment length (m), the reach (m) of its midpoints around a random node
/// of the graph, and its tries per bridge sample (setBridgeBias).
inline constexpr double kBridgeLength = 1.2;
inline constexpr double kBridgeReach = 2.0;
inline constexpr int kBridgeTries = 20;
/// @}

/// @anchor gExplorationRRG
/// @par Short description
/// A sliding-window rapidly-exploring random graph (DSVP's local stage) that records every
/// expansion failure. Samples are drawn in a disc around the root (radius = half the window's
/// diagonal, as DSVP), the nearest node is extended by min_extension..max_extension toward the
/// sample, and the attempt is classified along the motion: success adds a node (with RRG edges
/// to valid neighbours within the connection radius), a collision or untraversable terrain is an
/// occupied failure, entering unobserved space an unknown (frontier) failure, a target outside
/// the window a beyond-window failure. The failures plus the nodes are what the Graph Gain hull
/// wraps. In exploration mode the planner stops at its node budget (DSVP: 200 new nodes, or
/// 120 once a node with positive gain exists), or when the graph is saturated, and returns the
/// path to the best-scored node (exact when its score is positive). In goal mode it is an RRG
/// toward the problem's goal. Failure-aware classification needs MapValidityChecker +
/// ClassifyingMotionValidator (see installClassifier); with stock OMPL checkers every failed
/// motion counts as occupied.
///
/// @par Modes
/// The caller chooses the mode (setMode(), or the `mode` parameter: `goal` or `exploration`);
/// nothing infers it. The default is goal mode, so that the planner behaves as an ordinary OMPL
/// planner inside SimpleSetup or Benchmark.
/// - Exploration mode (Mode::kExploration; needs a ranker, see setRanker(): solve() reports
///   OMPL_ERROR and returns PlannerStatus::ABORT without one): DSVP's rules. With graphgain's
///   classifier and a RealVector(2|3)/SE2 space the graph is planar: nearest neighbours and
///   extensions use x, y only and the terrain decides each node's height. Connection radius
///   kDsvpConnectionFactor x max_extension (DSVP: 3 m). The graph's path metric is the 3-D
///   distance between node positions, the ranker's metric; the shortest paths go to the ranker in
///   ExplorationTree::path_predecessor, so the returned path is the path it scored.
/// - Goal mode (Mode::kGoal; a ranker, if set, is not used): an RRG on the whole space with the
///   state space's own distance() and interpolate() (SE2 rotations and R^3 heights are reached
///   exactly), goal bias, no minimum extension or vertex spacing. Connections use PRM*'s
///   k-nearest rule k = ceil(e (1 + 1/d) ln n) (d = the space's dimension, n = graph size; the rule
///   of OMPL's PRM* and RRT*'s k-nearest variant), so the neighbourhood shrinks with the graph.
///   They are made lazily (LazyPRM's idea), because growth must cost what RRT's does: when a
///   solution is extracted, the nodes of the tree path to the goal node get their k nearest
///   neighbours as candidate edges, the shortest path over tree and candidate edges is computed,
///   and only its candidate edges are motion-checked; if one is invalid, the shortest path over
///   validated edges (the tree's included) is returned. PlannerData exports the validated edges
///   only.
/// An explicit connection_radius overrides both rules: every new node gets all neighbours within
/// it (exploration mode: validated at once; goal mode: as lazy candidates).
///
/// @par Bounded iterations (exploration mode)
/// Growth stops at the first of: max_new_nodes new nodes; DSVP's early stop, re-checked after
/// every new node once min_new_nodes_with_gain new nodes exist (one ranking per new node, never
/// one per attempt); saturation_attempts consecutive attempts without a new node; DSVP's guard
/// of kDsvpAttemptGuardFactor x (nodes + 1) attempts; the termination condition. After the
/// condition fires the planner makes at most one ranker call (the final ranking, skipped when
/// the last check scored the final graph) plus one Dijkstra over the graph: that is the overrun
/// bound.
/// Failure records are merged per cell of the hull's down-sampling grid (the ranker's, see
/// ViewpointRanker::hullDownsampling), keeping the point the down-sampling would keep, so the
/// hull is that of all failures while the record count stays bounded by the window's cells.
/// On the planar terrain graph (R^2/R^3 with the classifier), a full-length extension in a
/// 2-degree heading sector in which one from the same node already failed is counted as failed
/// without a new motion check: a saturated window costs little more than its sampling.
///
/// @par V_ch across iterations (the paper's §III pruning)
/// setCarriedVch() hands the previous iteration's V_ch (getVch()) to the next solve(), which
/// prunes it against the new window (pruneCarriedVch(), margin carried_vch_margin) and adds the
/// kept points as failure records with parent -1 before the graph grows. The loop's order:
/// `vch = getVch(); seeds = node positions; clear(); setSeedNodes(seeds); setCarriedVch(vch);`
/// set the new start; `solve()` (carryOver() does the first four steps). clear() drops the graph,
/// the failures, the seeds and the carried V_ch.
/// @par External documentation
/// H. Zhu et al., DSVP: Dual-Stage Viewpoint Planner for Rapid Exploration by Dynamic
/// Expansion, IROS 2021; the Graph Gain paper (../shared/paper).
class ExplorationRRG : public ompl::base::Planner {
 public:
  /// What solve() plans for (see Modes).
  enum class Mode {
    kGoal,        ///< An RRG toward the problem definition's goal.
    kExploration  ///< DSVP's bounded local graph; the ranker picks the viewpoint.
  };

  /// Why the last solve() stopped growing its graph. OMPL's status says what was found (no
  /// node to lead to is TIMEOUT); this says which rule ended the growth, so that a tool does not
  /// report DSVP's attempt guard on a graph that cannot grow as a time-out.
  enum class StopReason {
    kNone,          ///< No solve() yet, or it returned before growing (invalid start).
    kTerminated,    ///< The termination condition fired (time limit, or a caller's stop).
    kMaxNewNodes,   ///< max_new_nodes new nodes were added.
    kPositiveGain,  ///< min_new_nodes_with_gain new nodes and one with a positive score.
    kSaturated,     ///< saturation_attempts attempts in a row added no node.
    kAttemptGuard,  ///< DSVP's guard: more attempts than kDsvpAttemptGuardFactor x nodes.
    kGoalReached    ///< Goal mode: a node satisfies the goal.
  };
  /// Snake-case name ("attempt_guard", ...).
  static const char* toString(StopReason r);

  explicit ExplorationRRG(const ompl::base::SpaceInformationPtr& si);
  ~ExplorationRRG() override;

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// Drops the graph, the failure records, the seeds and the carried V_ch.
  void clear() override;
  void setup() override;
  /// Exports the graph (start vertex = the root), the failure records (see PlannerDataTag) and
  /// the properties of the last solve(). The node the last solution path leads to (exploration
  /// mode: the chosen viewpoint; goal mode: the node nearest the goal) is a goal vertex, as in
  /// RRT's getPlannerData().
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Goal or exploration mode (default Mode::kGoal). Takes effect at the next solve(); the
  /// graph of an earlier solve() is kept, so change it only after clear().
  void setMode(Mode mode) { mode_ = mode; }
  Mode getMode() const { return mode_; }
  /// The `mode` parameter's form of setMode(): "goal" or "exploration"; throws ompl::Exception
  /// on any other name.
  void setModeName(const std::string& name);
  std::string getModeName() const;

  /// The ranker that scores nodes, required by exploration mode and unused in goal mode.
  void setRanker(ViewpointRankerPtr ranker) { ranker_ = std::move(ranker); }
  const ViewpointRankerPtr& getRanker() const { return ranker_; }

  /// Nodes of a previous iteration's graph (DSVP's dynamic expansion). At the next solve() the
  /// seeds inside the new window whose state is still valid and that connect to the graph by a
  /// valid motion within the connection radius are kept; the rest are dropped.
  void setSeedNodes(std::vector<Vec3> positions) { seeds_ = std::move(positions); }
  /// The seeds the next solve() will use (solve() consumes them).
  const std::vector<Vec3>& getSeedNodes() const { return seeds_; }

  /// The previous iteration's V_ch (getVch()), used by the next solve() in exploration mode:
  /// pruned against the new window, then added to the failure records (parent -1).
  void setCarriedVch(std::vector<VchPoint> points) { carried_ = std::move(points); }
  /// The V_ch the next solve() will carry, before pruning (solve() consumes it).
  const std::vector<VchPoint>& getCarriedVch() const { return carried_; }
  /// V_ch of the last solve(): every node (successful) and every failure record (carried ones
  /// included), i.e. the hull input of the last ranking.
  std::vector<VchPoint> getVch() const;
  /// Prepares the next iteration: seeds = the graph's node positions, carried V_ch = getVch(),
  /// then drops the graph and the records (as clear(), but keeping those two). Set the new
  /// start in the problem definition before the next solve().
  void carryOver();

  /// Seeds the planner's own random generator (sampling in the window); with a fixed seed the
  /// exploration mode is deterministic (same graph, same failures). Without it the generator
  /// takes its seed from OMPL's global one (ompl::RNG::setSeed) when setup() or solve() first
  /// needs it, never at construction: a planner made only to check parameters (see
  /// validatePlannerParams) must not start OMPL's random number generation, or a later
  /// ompl::RNG::setSeed no longer seeds the stock planners.
  void setSeed(std::uint32_t seed) { rng_.emplace(seed); }

  /// The graph and failure records of the last solve() (empty before any).
  const ExplorationTree& getExplorationTree() const { return tree_; }
  /// Scores of the last ranking, one per node (empty without a ranker).
  const std::vector<double>& getNodeScores() const { return scores_; }
  /// Extension attempts of the last solve() that failed (before merging records per cell).
  unsigned long getFailedAttempts() const { return failed_attempts_; }
  /// The rule that ended the last solve()'s growth.
  StopReason getStopReason() const { return stop_reason_; }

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
  /// 0 (default): the mode's rule (see Modes); > 0: connect to every neighbour within it.
  /// min_extension, max_extension and min_vertex_spacing likewise take 0 (their default) as
  /// "auto": with the map classifier DSVP's values (kDsvpMinExtension, kDsvpMaxExtension,
  /// kDsvpMinVertexSpacing), otherwise SelfConfig's range for max_extension and no minimum.
  /// The resolved values are used from setup() on; the parameters keep reading 0, so that
  /// getParams() -> setParams() round-trips.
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
  /// Fraction of exploration samples drawn by the bridge test (0: none, DSVP): a segment of
  /// kBridgeLength, its midpoint within kBridgeReach of a random node, whose ends both lie in
  /// occupied voxels at body height and whose midpoint lies in a free one gives the midpoint, a
  /// point in a door or a gap; with none found in kBridgeTries tries the sample is uniform. Off
  /// in exploration: on the office world it moved which seed fails to leave its start room, not
  /// how many (docs/decisions/0013-bridge-samples.md).
  void setBridgeBias(double v);
  double getBridgeBias() const { return bridge_bias_; }
  /// Exploration mode stops growing after this many consecutive attempts without a new node
  /// (default 10000; docs/decisions/0004-saturation-attempts-10000.md gives the measurements).
  void setSaturationAttempts(unsigned v);
  unsigned getSaturationAttempts() const { return saturation_attempts_; }
  /// Exploration mode keeps one failure record per hull down-sampling cell (default true); goal
  /// mode keeps every record (its space need not be metric).
  void setMergeFailures(bool v) { merge_failures_ = v; }
  bool getMergeFailures() const { return merge_failures_; }
  /// How far beyond the new window carried V_ch points are kept, as beyond-window (default
  /// 2 m: the official Graph Gain code keeps a 15-17 m ring around its 15 m window).
  void setCarriedVchMargin(double v);
  double getCarriedVchMargin() const { return carried_vch_margin_; }
  /// @}

 protected:
  /// A graph node: the OMPL state, its tree parent and graph neighbours.
  struct Node {
    ompl::base::State* state = nullptr;
    int index = 0;
    int parent = -1;
    Vec3 position = Vec3::Zero();
    std::vector<int> neighbours;  // validated edges (the tree parent included)
    std::vector<int> candidates;  // goal mode: connections not validated yet (lazy)
    // Heading sectors (kDirectionBins per turn) in which a full-length extension from this node
    // failed (exploration mode on the terrain; empty until the first failure).
    std::vector<std::uint64_t> failed_directions;
  };
  static constexpr int kDirectionBins = 180;

  enum class Extension { kAdded, kFailed, kSkipped };

  void freeMemory();
  void clearGraph();
  int addNode(ompl::base::State* state, int parent, const Vec3& position);
  Node* nearest(const Node& query) const;
  void connectNeighbours(int node);
  void addKNearestCandidates(int node);
  Extension extend(ompl::base::State* sample, ompl::base::State* scratch);
  void recordFailure(const Vec3& position, PointLabel label, int parent, double fraction,
                     const ompl::base::State* like);
  void startIteration(const ompl::base::State* start);
  void reuseSeeds();
  void addCarriedVch();
  bool insideWindow(const Vec3& p) const;
  void sampleInWindow(ompl::base::State* out);
  double nodeDistance(const Node* a, const Node* b) const;
  // Orders neighbours at equal distance from `from` by node index (see the definition).
  void orderTies(const Node* from, std::vector<Node*>& nbrs) const;
  double edgeLength(const Node* a, const Node* b) const;
  std::vector<double> shortestCosts(std::vector<int>* previous, bool with_candidates,
                                    int stop_at) const;
  std::vector<int> validatedPath(int target);
  bool validateEdge(int a, int b);
  void rebuildTree();
  void rank();
  void validateParameters() const;
  ompl::RNG& rng();
  bool exploring() const { return mode_ == Mode::kExploration; }

  ompl::base::StateSamplerPtr sampler_;
  std::shared_ptr<ompl::NearestNeighbors<Node*>> nn_;
  std::vector<Node*> nodes_;
  NodeGrid spacing_grid_;  // the planar graph's nodes: minimum vertex spacing, nearest node
  // OMPL states of the failure records, made on demand by getPlannerData (a record costs no
  // state allocation during growth), and the heading each record's state gets.
  mutable std::vector<ompl::base::State*> failure_states_;
  std::vector<double> failure_yaw_;
  std::vector<Node*> neighbour_scratch_;
  FailureCellFilter failure_cells_;
  ExplorationTree tree_;
  std::vector<double> scores_;
  std::size_t scored_nodes_ = 0;  // graph size of the last ranking (0: not ranked)
  int solution_node_ = -1;        // the last solution path's end node (-1: none)
  std::vector<Vec3> seeds_;
  std::vector<VchPoint> carried_;
  ViewpointRankerPtr ranker_;
  Mode mode_ = Mode::kGoal;
  std::optional<StateAdapter> adapter_;
  const ClassifyingMotionValidator* classifier_ = nullptr;
  std::optional<ompl::RNG> rng_;  // made on first use, see setSeed()
  Vec3 root_position_ = Vec3::Zero();

  double window_half_x_ = 15.0;
  double window_half_y_ = 15.0;
  // 0 = auto for the next four; setup() resolves them into min_ext_, max_ext_, spacing_.
  double min_extension_ = 0.0;
  double max_extension_ = 0.0;
  double connection_radius_ = 0.0;
  double min_vertex_spacing_ = 0.0;
  unsigned max_new_nodes_ = 200;
  unsigned min_new_nodes_with_gain_ = 120;
  double goal_bias_ = 0.05;
  double sample_radius_ = 0.0;  // 0: half the window diagonal
  double bridge_bias_ = 0.0;
  // One bridge-test sample (sensor position, world frame) into `out`; false when none was found.
  bool bridgeSample(Vec3* out);
  unsigned saturation_attempts_ = 10000;
  bool merge_failures_ = true;
  double carried_vch_margin_ = 2.0;

  // Resolved values used by solve().
  double min_ext_ = 0.0, max_ext_ = 0.0, spacing_ = 0.0, disc_ = 0.0;
  bool pinned_ = false;  // exploration mode with the classifier: planar graph on the terrain

  std::atomic<unsigned long> iterations_{0};
  std::atomic<unsigned long> failure_count_{0};  // records of this solve (carried excluded)
  std::atomic<unsigned long> node_count_{0};
  unsigned long failed_attempts_ = 0;
  unsigned long new_nodes_ = 0;
  StopReason stop_reason_ = StopReason::kNone;
};

/// Allocator for Benchmark::addPlannerAllocator and SimpleSetup::setPlannerAllocator.
ompl::base::PlannerPtr allocExplorationRRG(const ompl::base::SpaceInformationPtr& si);

}  // namespace gg::planners

#endif  // GG_PLANNERS_EXPLORATION_RRG_H_
