#ifndef GG_COMMON_EXPLORATION_TREE_H_
#define GG_COMMON_EXPLORATION_TREE_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "gg/common/types.h"

namespace gg {

/// Label of a hull input point (the paper's V_ch): a tree node, or where an expansion failed.
enum class PointLabel : std::uint8_t {
  kSuccessful = 0,   ///< A tree node (the extension succeeded).
  kOccupied = 1,     ///< The extension hit an obstacle or untraversable terrain.
  kUnknown = 2,      ///< The extension entered unobserved space (a frontier).
  kBeyondWindow = 3  ///< The extension's target lay outside the sliding window.
};

/// Human-readable label name ("successful", "occupied", "unknown", "beyond_window").
inline const char* toString(PointLabel l) {
  switch (l) {
    case PointLabel::kSuccessful:
      return "successful";
    case PointLabel::kOccupied:
      return "occupied";
    case PointLabel::kUnknown:
      return "unknown";
    case PointLabel::kBeyondWindow:
      return "beyond_window";
  }
  return "invalid";
}

/// One recorded expansion failure, or a V_ch point carried over from an earlier iteration.
struct ExpansionFailure {
  Vec3 position = Vec3::Zero();  ///< Where the extension failed (sensor position, world frame).
  PointLabel label = PointLabel::kOccupied;
  /// Index of the tree node the extension started from; -1 for a V_ch point carried over from a
  /// previous planning iteration (the paper's pruning rule), which may also be labelled
  /// successful (a node of an earlier graph).
  int parent = -1;
  double fraction = 0.0;  ///< Fraction along the attempted edge at which it failed, in [0, 1].
};

/// One point of the hull input V_ch (world frame, sensor position): a graph node (successful)
/// or an expansion-failure record with its label. The planner carries these from one iteration
/// to the next, and a saved planning problem (gg::bench::PlannerProblem) stores them.
struct VchPoint {
  Vec3 position = Vec3::Zero();
  PointLabel label = PointLabel::kSuccessful;
};

/// A node of the planner's tree/graph (sensor position, world frame).
struct TreeNode {
  Vec3 position = Vec3::Zero();
  int parent = -1;              ///< Tree parent (-1 for the root).
  double cost_from_root = 0.0;  ///< Path length from the root along the graph's shortest path.
};

/// What the planner hands to the viewpoint ranker: the tree/graph plus the failure records.
/// This is OMPL-free so that the hull and gain modules can consume it.
struct ExplorationTree {
  std::vector<TreeNode> nodes;             ///< nodes[root] is the robot's position.
  std::vector<std::pair<int, int>> edges;  ///< Undirected graph edges (i < j).
  std::vector<ExpansionFailure> failures;
  int root = 0;
  /// Optional: the predecessor of every node on its shortest path from the root (-1 for the root
  /// and for unreachable nodes), with TreeNode::cost_from_root as the path length. When it has
  /// one entry per node, consumers (the ranker) use these paths instead of recomputing them, so
  /// the planner's solution path and the scored path are the same. Empty: not provided.
  std::vector<int> path_predecessor;
};

}  // namespace gg

#endif  // GG_COMMON_EXPLORATION_TREE_H_
