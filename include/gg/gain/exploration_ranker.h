#ifndef GG_GAIN_EXPLORATION_RANKER_H_
#define GG_GAIN_EXPLORATION_RANKER_H_

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"
#include "gg/gain/gain_config.h"
#include "gg/gain/gain_evaluator.h"
#include "gg/hull/hull_config.h"
#include "gg/hull/labeled_polygon.h"
#include "gg/map/occupancy_map.h"

namespace gg::gain {

/// Wall-clock time of the phases of one rank() call (milliseconds).
struct RankingTimings {
  double hull_ms = 0.0;   ///< buildHull() (Graph Gain only).
  double gain_ms = 0.0;   ///< prepare() and the volumetric gain of every node.
  double score_ms = 0.0;  ///< Shortest paths, DSVP's transforms and the path scores.
  double total_ms = 0.0;
  /// Graph Gain: reading the map's known columns, part of gain_ms; 0 when this ranking reused
  /// the raster its solve read already (the map and the root did not change).
  double known_ms = 0.0;
  /// What reading the raster this ranking used cost, whether this ranking read it or reused it.
  double known_raster_ms = 0.0;

  /// Hull + gain of one ranking with the raster's read counted once, as a planning iteration
  /// pays for it whichever of its rankings read it: the per-iteration gain time.
  double iterationGainMs() const { return hull_ms + gain_ms - known_ms + known_raster_ms; }
};

/// The outcome of rank(): one entry per node of the tree, in the tree's order.
struct RankingResult {
  std::vector<double> volumetric_gain;   ///< GainValue::volume_m3 of every node (m^3).
  std::vector<double> exploration_gain;  ///< After DSVP's transforms (0 for the root).
  std::vector<double> score;             ///< Path score: exploration gains summed root -> node.
  std::vector<double> path_length;       ///< Shortest-path length from the root (inf: none).
  int best = -1;                         ///< Node of the highest positive score, or -1.
  double best_score = 0.0;
  std::vector<int> best_path;     ///< Node indices root -> best (empty without best).
  std::size_t hull_vertices = 0;  ///< Vertices of the hull used (Graph Gain).
  RankingTimings timings;
};

/// Ranks the viewpoints of an exploration tree with DSVP's exploration gain
/// (`DualStateGraph::getGain`) on top of a volumetric gain (Graph Gain or Unknown Gain).
///
/// For every node v other than the root, with a shortest path P from the root (Dijkstra over
/// `tree.edges` plus the parent links, edge cost = 3-D length, ties to the first settled; or,
/// when the tree carries them, its own `path_predecessor` chains with `cost_from_root` as the
/// length, so the planner's solution path is the scored path; malformed chains fall back to
/// Dijkstra):
/// 1. g = volumetric gain of v (0 when v has no path);
/// 2. g = 0 when |v - root| < `min_gain_range_m` (the root is the robot);
/// 3. if g > 0 and an exploration direction e is set: g /= branchSimilarityDivisor(DTW), DTW
///    between P's vertices (x, y) and |P| points root + e * (length(P) / |P|) * i, i = 1..|P|;
/// 4. g *= degressive_coeff / length(P) * exp(density_coeff * N), N = 1 + the number of nodes
///    (v included) within `surround_range_m` of v (3-D);
/// 5. score(v) = sum of g over P (root included, whose g is 0).
/// The best node has the largest score > 0, the lowest index among equals (DSVP keeps the
/// first strict maximum).
///
/// The exploration direction is state: DSVP sets it after each successful plan to the unit
/// x/y vector from the root to the chosen node. rank() does not change it; call
/// setPreviousPath(result.best_path positions) once the plan is adopted.
/// Not thread-safe (the evaluator keeps scratch buffers).
class ExplorationRanker {
 public:
  /// The evaluator is makeGainEvaluator(map, config).
  /// @param[in] map the robot's map; must outlive the ranker.
  /// @throws gg::ConfigError when a config is invalid.
  ExplorationRanker(const map::OccupancyMap& map, const GainConfig& config,
                    const hull::HullConfig& hull_config = hull::HullConfig());
  /// With a given evaluator (another gain, or a test double). `config` still supplies the
  /// window and the ranking parameters, and `config.method == kGraph` still builds the hull
  /// that is handed to the evaluator's prepare().
  ExplorationRanker(std::unique_ptr<GainEvaluator> evaluator, const GainConfig& config,
                    const hull::HullConfig& hull_config = hull::HullConfig());
  ~ExplorationRanker();
  ExplorationRanker(const ExplorationRanker&) = delete;
  ExplorationRanker& operator=(const ExplorationRanker&) = delete;

  /// Scores every node of `tree` (world frame; see the class comment). An empty tree gives empty
  /// vectors.
  RankingResult rank(const ExplorationTree& tree);

  /// Sets the exploration direction from the previous plan's path: the unit x/y vector from
  /// its first to its last point. A path shorter than two distinct points clears it.
  void setPreviousPath(const std::vector<Vec3>& path);
  /// Sets the exploration direction (normalised; a zero or non-finite vector clears it).
  void setExplorationDirection(const Vec2& direction);
  void clearExplorationDirection() { direction_.reset(); }
  const std::optional<Vec2>& explorationDirection() const { return direction_; }

  const GainConfig& config() const { return config_; }
  const hull::HullConfig& hullConfig() const { return hull_config_; }
  /// The hull of the last rank() (empty for Unknown Gain), in the map frame: add frameOrigin()
  /// to its vertices for world coordinates.
  const hull::LabeledPolygon& lastHull() const { return hull_; }

  /// World position of the map frame (OccupancyMap::frameOrigin) that the hull and the gains
  /// work in; rank() takes world-frame trees and translates them. Set from the map by the map
  /// constructor; zero (world frame) by default with a given evaluator.
  const Vec3& frameOrigin() const { return frame_origin_; }
  void setFrameOrigin(const Vec3& origin) { frame_origin_ = origin; }

 private:
  void shortestPaths(const ExplorationTree& tree, RankingResult* out);
  bool adoptTreePaths(const ExplorationTree& tree, RankingResult* out);
  void densities(const ExplorationTree& tree);
  const ExplorationTree& inMapFrame(const ExplorationTree& tree);
  // Reads known_ for this root and window; false when the raster already read still holds.
  bool readKnownColumns(const Vec3& robot, const Aabb& window);
  // The tree with the map's occupied columns near V_ch added as occupied failures (walls).
  const ExplorationTree& withWalls(const ExplorationTree& tree, double z);

  GainConfig config_;
  hull::HullConfig hull_config_;
  std::unique_ptr<GainEvaluator> evaluator_;
  std::optional<Vec2> direction_;
  hull::LabeledPolygon hull_;
  Vec3 frame_origin_ = Vec3::Zero();
  const map::OccupancyMap* map_ = nullptr;  // the map constructor's; Graph Gain's known columns
  KnownColumns known_;
  // What known_ was read for (readKnownColumns() reads again only when one of them changed).
  bool known_valid_ = false;
  Vec3 known_robot_ = Vec3::Zero();
  std::uint64_t known_revision_ = 0, known_forget_revision_ = 0;
  double known_read_ms_ = 0.0;  // what the last read of known_ cost
  ExplorationTree wall_tree_;   // withWalls()' copy, reused
  std::uint64_t wallBucket(const Vec2& p) const;
  void markWallsNear(const Vec2& p);
  std::vector<Vec2> wall_columns_;  // the occupied columns' centres of known_
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> wall_buckets_;  // by radius cells
  std::vector<std::uint8_t> wall_near_;                // per wall column: near a V_ch point
  std::unordered_map<std::uint64_t, Vec2> wall_best_;  // per hull cell, the wall point kept
  std::size_t walls_nodes_seen_ = 0, walls_failures_seen_ = 0;  // tree points already marked
  Vec3 walls_last_node_ = Vec3::Zero(), walls_last_failure_ = Vec3::Zero();
  ExplorationTree local_tree_;  // the map-frame copy of the tree when the frame is shifted
  // Unknown Gain's gains by node position (bit patterns), for the rankings of one solve: a
  // node's gain depends only on its position, the map and the window (the robot's position),
  // so while those are unchanged a node scored by an earlier ranking is not evaluated again
  // (the planner's early stop ranks the graph once per new node). Exact; rank() clears it when
  // the robot, the map's revision or its forget revision differ from the stamps.
  struct PositionHash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const;
  };
  std::unordered_map<std::array<std::uint64_t, 3>, double, PositionHash> unknown_memo_;
  Vec3 memo_robot_ = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  std::uint64_t memo_revision_ = 0, memo_forget_revision_ = 0;
  // Scratch reused across calls.
  std::vector<int> predecessor_;
  std::vector<char> chain_state_;
  std::vector<int> density_;
  std::vector<int> order_;
  std::vector<int> path_;
  std::vector<Vec2> path_xy_;
  std::vector<Vec2> reference_;
  std::vector<double> dtw_rows_;
  std::vector<std::vector<std::pair<int, double>>> adjacency_;
};

}  // namespace gg::gain

#endif  // GG_GAIN_EXPLORATION_RANKER_H_
