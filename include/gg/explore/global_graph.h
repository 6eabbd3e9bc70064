#ifndef GG_EXPLORE_GLOBAL_GRAPH_H_
#define GG_EXPLORE_GLOBAL_GRAPH_H_

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::explore {

/// A place the local stage found worth visiting that the robot has not visited since: a node
/// of a local graph whose volumetric gain (of the deciding method) was positive.
struct Candidate {
  int node = -1;         ///< Global graph node.
  int iteration = 0;     ///< Local iteration that last scored it (DSVP: the most recent wins).
  double gain_m3 = 0.0;  ///< Its volumetric gain then.
};

/// DSVP's global graph: the union of every local graph (nodes and validated edges), with the
/// relocation candidates of the global stage.
///
/// Local nodes closer than `merge_distance` (3-D) to an existing global node are that node
/// (seeds re-inserted by the next local graph keep their positions, so they merge exactly).
/// Candidates: after each local iteration, candidates within `refresh_radius` (x/y) of a node of
/// that local graph are dropped, since the new graph scored their surroundings again, and the
/// local nodes with positive volumetric gain become candidates. The global stage takes the most
/// recent candidate (highest iteration, then highest gain, then lowest node) that is reachable
/// on the graph and farther than `min_distance` from the robot.
class GlobalGraph {
 public:
  explicit GlobalGraph(double merge_distance = 0.05, double refresh_radius = 1.0);

  /// Merges a local graph; returns the global index of each local node.
  std::vector<int> merge(const ExplorationTree& tree);
  /// Replaces the candidates around `tree`'s nodes with those of positive `volumetric_gain`
  /// (one entry per local node; `global_ids` from merge()).
  void refreshCandidates(const ExplorationTree& tree, const std::vector<int>& global_ids,
                         const std::vector<double>& volumetric_gain, int iteration);
  /// Adds the edge a-b (validated by the caller); nothing when it exists or a == b.
  void link(int a, int b) { addEdge(a, b); }
  /// Removes the edge a-b (found invalid in the current map); returns whether it existed.
  bool removeEdge(int a, int b);
  /// Drops every candidate within `radius` (x/y) of `p`; returns how many.
  std::size_t cleanCandidates(const Vec2& p, double radius);

  /// The relocation target from node `from` (see the class comment) and the node path to it, or
  /// nullopt when no candidate is left; unreachable candidates are dropped on the way.
  std::optional<std::pair<Candidate, std::vector<int>>> relocation(int from, double min_distance);
  /// Shortest path (A* with the Euclidean heuristic) between two nodes; empty when unreachable.
  std::vector<int> shortestPath(int from, int to) const;
  /// Path lengths on the graph (Dijkstra) from node `from` to every node; infinity where
  /// unreachable.
  std::vector<double> distancesFrom(int from) const;
  /// The node nearest to `p` (3-D) among those whose height differs from p's by at most
  /// `max_dz` (the robot's storey, with the robot's layer gap); the nearest of all when none is;
  /// -1 on an empty graph. A node straight below on the deck under the robot can be nearer in 3-D
  /// than one of the robot's own deck a few metres away; a path from it would start with a drop.
  int nearest(const Vec3& p, double max_dz = std::numeric_limits<double>::infinity()) const;
  /// The node x/y-nearest to `p` within `max_xy` whose height differs by at most `max_dz`, or -1.
  int nearestWithin(const Vec3& p, double max_xy, double max_dz) const;
  /// The same search, nearest first, for the first node that `accept` takes; -1 when none.
  int nearestWithin(const Vec3& p, double max_xy, double max_dz,
                    const std::function<bool(int)>& accept) const;

  const std::vector<Vec3>& nodes() const { return nodes_; }
  const std::vector<std::vector<int>>& adjacency() const { return adjacency_; }
  std::size_t edgeCount() const { return edge_count_; }
  const std::vector<Candidate>& candidates() const { return candidates_; }

 private:
  std::int64_t cellKey(const Vec3& p) const;
  int find(const Vec3& p) const;
  void addEdge(int a, int b);

  double merge_distance_;
  double refresh_radius_;
  double cell_;
  std::vector<Vec3> nodes_;
  std::vector<std::vector<int>> adjacency_;
  std::unordered_map<std::int64_t, std::vector<int>> grid_;
  std::vector<Candidate> candidates_;
  std::size_t edge_count_ = 0;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_GLOBAL_GRAPH_H_
