#ifndef GG_EXPLORE_FRONTIER_TARGET_H_
#define GG_EXPLORE_FRONTIER_TARGET_H_

#include <functional>
#include <optional>
#include <vector>

#include "gg/common/types.h"
#include "gg/explore/frontiers.h"
#include "gg/explore/global_graph.h"

namespace gg::explore {

/// The parameters of the global stage's frontier relocation (see chooseFrontierTarget()).
struct FrontierTargetConfig {
  double link_m = 1.2;          ///< Frontiers within this (x/y) of each other are one cluster.
  double clean_radius_m = 3.0;  ///< Only nodes farther (x/y) than this from the robot count.
  double reach_m = 20.0;        ///< A cluster's node lies within this (x/y) of its frontier.
  double max_dz_m = 0.65;       ///< ... and within this height of it (same storey).
};

/// Whether the global-graph node at `node` sees the frontier `frontier` (the loop passes
/// Frontiers::visible() on the robot's map).
using FrontierVisibility = std::function<bool(const Vec3& node, const Vec3& frontier)>;

/// The relocation target chooseFrontierTarget() picks.
struct FrontierTarget {
  int node = -1;      ///< The global-graph node to drive to.
  int frontier = -1;  ///< The index in the frontier list of the cluster's representative.
};

/// What chooseFrontierTarget() decides.
struct FrontierChoice {
  std::optional<FrontierTarget> target;  ///< nullopt: no cluster qualifies.
  /// Representatives of the clusters no node can reach, for Frontiers::clean(): the caller
  /// gives them up for good.
  std::vector<Vec3> give_up;
};

/// The global stage's frontier relocation: the frontier cluster nearest along the global graph
/// from node `from`, in two passes.
///
/// A cluster (Frontiers::clusters() with `config.link_m`) is represented by its frontier x/y-
/// nearest to the robot (the first such in list order) and reached at the global-graph node
/// x/y-nearest to that frontier within `config.reach_m` and `config.max_dz_m`
/// (GlobalGraph::nearestWithin) that lies farther than `config.clean_radius_m` (x/y) from the
/// robot (node `from`).
/// - The first pass takes only clusters of at least three frontiers, at a node that `visible`
///   says sees the frontier.
/// - The second pass, reached only when the first finds no target, takes every cluster, at any
///   such node; a cluster without one is returned in `give_up`.
/// In either pass a cluster whose node is unreachable from `from` on the graph, or within
/// `min_distance` (x/y) of the robot, is skipped (not given up). Of the others the one of least
/// path cost wins; ties go to the cluster that comes first (Frontiers::clusters' order).
/// An empty frontier list, or no qualifying cluster in either pass, gives no target.
FrontierChoice chooseFrontierTarget(const GlobalGraph& graph,
                                    const std::vector<Frontiers::Frontier>& frontiers, int from,
                                    double min_distance, const FrontierTargetConfig& config,
                                    const FrontierVisibility& visible);

}  // namespace gg::explore

#endif  // GG_EXPLORE_FRONTIER_TARGET_H_
