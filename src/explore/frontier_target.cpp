#include "gg/explore/frontier_target.h"

#include <cmath>

namespace gg::explore {

FrontierChoice chooseFrontierTarget(const GlobalGraph& graph,
                                    const std::vector<Frontiers::Frontier>& frontiers, int from,
                                    double min_distance, const FrontierTargetConfig& config,
                                    const FrontierVisibility& visible) {
  // The first pass takes DSVP's kind of target: clusters of at least three frontiers (a lone
  // one is a hole the LiDAR left in a wall or floor), at a node that sees the frontier, so that
  // a frontier behind a wall does not count. The second takes any cluster, as a frontier behind
  // a door may be seen by no node yet. Only nodes beyond the clean radius of the robot count:
  // the robot has just looked from the nodes it stands at, and a frontier it saw from there
  // without observing it may be observable from elsewhere (railing alcove, Graph Gain seed 2:
  // the alcove's frontiers, seen through the railing from the node in front of it, were given
  // up and the run ended at 74 %).
  // Nearest first, not DSVP's newest first: the newest frontiers lie where the robot has just
  // been, often pockets it cannot see into, and chasing them one by one left whole corridors
  // unexplored when the run stalled (default world, seeds 2 and 5).
  FrontierChoice out;
  if (frontiers.empty()) return out;
  const std::vector<std::vector<int>> groups = Frontiers::clusters(frontiers, config.link_m);
  const std::vector<double> cost = graph.distancesFrom(from);
  const Vec2 robot = graph.nodes()[from].head<2>();
  const double clean2 = config.clean_radius_m * config.clean_radius_m;
  const auto away = [&](int n) {
    return (graph.nodes()[n].head<2>() - robot).squaredNorm() > clean2;
  };
  for (const bool strict : {true, false}) {
    int best_node = -1, best_frontier = -1;
    for (const std::vector<int>& g : groups) {
      if (strict && g.size() < 3) continue;
      int rep = g.front();
      for (int k : g) {
        const double dk = (frontiers[k].position.head<2>() - robot).squaredNorm();
        if (dk < (frontiers[rep].position.head<2>() - robot).squaredNorm()) rep = k;
      }
      const Vec3& f = frontiers[rep].position;
      const int node = strict ? graph.nearestWithin(
                                    f, config.reach_m, config.max_dz_m,
                                    [&](int n) { return away(n) && visible(graph.nodes()[n], f); })
                              : graph.nearestWithin(f, config.reach_m, config.max_dz_m, away);
      if (strict && node < 0) continue;  // left to the second pass
      if (node < 0) {
        out.give_up.push_back(f);
        continue;
      }
      const double d = (graph.nodes()[node].head<2>() - robot).norm();
      // Unreachable now is not given up: the graph may reach it after the next windows.
      if (!std::isfinite(cost[node])) continue;
      if (d <= min_distance) continue;
      if (best_node < 0 || cost[node] < cost[best_node]) {
        best_node = node;
        best_frontier = rep;
      }
    }
    if (best_node >= 0) {
      out.target = FrontierTarget{best_node, best_frontier};
      return out;
    }
  }
  return out;
}

}  // namespace gg::explore
