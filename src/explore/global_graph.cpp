#include "gg/explore/global_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace gg::explore {

GlobalGraph::GlobalGraph(double merge_distance, double refresh_radius)
    : merge_distance_(merge_distance),
      refresh_radius_(refresh_radius),
      cell_(std::max(0.5, merge_distance)) {}

std::int64_t GlobalGraph::cellKey(const Vec3& p) const {
  // 21 bits per axis around the origin: +-5e5 cells of 0.5 m, far beyond any OctoMap world.
  const auto axis = [this](double v) {
    return static_cast<std::int64_t>(std::floor(v / cell_)) + (std::int64_t{1} << 20);
  };
  return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

int GlobalGraph::find(const Vec3& p) const {
  const double limit2 = merge_distance_ * merge_distance_;
  int best = -1;
  double best2 = limit2;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = grid_.find(cellKey(p + Vec3(dx, dy, dz) * cell_));
        if (it == grid_.end()) continue;
        for (int i : it->second) {
          const double d2 = (nodes_[i] - p).squaredNorm();
          if (d2 <= best2) {
            best2 = d2;
            best = i;
          }
        }
      }
    }
  }
  return best;
}

void GlobalGraph::addEdge(int a, int b) {
  if (a == b) return;
  std::vector<int>& na = adjacency_[a];
  if (std::find(na.begin(), na.end(), b) != na.end()) return;
  na.push_back(b);
  adjacency_[b].push_back(a);
  ++edge_count_;
}

std::vector<int> GlobalGraph::merge(const ExplorationTree& tree) {
  std::vector<int> ids(tree.nodes.size(), -1);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const Vec3& p = tree.nodes[i].position;
    int id = find(p);
    if (id < 0) {
      id = static_cast<int>(nodes_.size());
      nodes_.push_back(p);
      adjacency_.emplace_back();
      grid_[cellKey(p)].push_back(id);
    }
    ids[i] = id;
  }
  // Tree links and graph edges were both validated by the planner's motion checks.
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    if (tree.nodes[i].parent >= 0) addEdge(ids[i], ids[tree.nodes[i].parent]);
  }
  for (const auto& [a, b] : tree.edges) addEdge(ids[a], ids[b]);
  return ids;
}

void GlobalGraph::refreshCandidates(const ExplorationTree& tree, const std::vector<int>& global_ids,
                                    const std::vector<double>& volumetric_gain, int iteration) {
  const double r2 = refresh_radius_ * refresh_radius_;
  const auto near_tree = [&](const Vec3& p) {
    for (const TreeNode& n : tree.nodes) {
      if ((n.position.head<2>() - p.head<2>()).squaredNorm() <= r2) return true;
    }
    return false;
  };
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                   [&](const Candidate& c) { return near_tree(nodes_[c.node]); }),
                    candidates_.end());
  for (std::size_t i = 0; i < tree.nodes.size() && i < volumetric_gain.size(); ++i) {
    if (volumetric_gain[i] > 0.0) {
      candidates_.push_back(Candidate{global_ids[i], iteration, volumetric_gain[i]});
    }
  }
}

bool GlobalGraph::removeEdge(int a, int b) {
  std::vector<int>& na = adjacency_[a];
  const auto it = std::find(na.begin(), na.end(), b);
  if (it == na.end()) return false;
  na.erase(it);
  std::vector<int>& nb = adjacency_[b];
  nb.erase(std::find(nb.begin(), nb.end(), a));
  --edge_count_;
  return true;
}

std::size_t GlobalGraph::cleanCandidates(const Vec2& p, double radius) {
  const std::size_t before = candidates_.size();
  const double r2 = radius * radius;
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                   [&](const Candidate& c) {
                                     return (nodes_[c.node].head<2>() - p).squaredNorm() <= r2;
                                   }),
                    candidates_.end());
  return before - candidates_.size();
}

std::optional<std::pair<Candidate, std::vector<int>>> GlobalGraph::relocation(int from,
                                                                              double min_distance) {
  // Most recent first; ties by gain, then by node index, so the choice is deterministic.
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    if (a.iteration != b.iteration) return a.iteration > b.iteration;
    if (a.gain_m3 != b.gain_m3) return a.gain_m3 > b.gain_m3;
    return a.node < b.node;
  });
  const Vec2 robot = nodes_[from].head<2>();
  while (!candidates_.empty()) {
    const Candidate c = candidates_.front();
    if ((nodes_[c.node].head<2>() - robot).norm() > min_distance) {
      std::vector<int> path = shortestPath(from, c.node);
      if (!path.empty()) return std::make_pair(c, std::move(path));
    }
    // Unreachable on the graph, or where the robot already is: it cannot be relocated to.
    candidates_.erase(candidates_.begin());
  }
  return std::nullopt;
}

std::vector<int> GlobalGraph::shortestPath(int from, int to) const {
  const int n = static_cast<int>(nodes_.size());
  if (from < 0 || to < 0 || from >= n || to >= n) return {};
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  using Item = std::pair<double, int>;  // (cost + heuristic, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[from] = 0.0;
  open.emplace((nodes_[to] - nodes_[from]).norm(), from);
  while (!open.empty()) {
    const int i = open.top().second;
    const double f = open.top().first;
    open.pop();
    if (i == to) break;
    if (f > cost[i] + (nodes_[to] - nodes_[i]).norm() + 1e-9) continue;  // stale entry
    for (int j : adjacency_[i]) {
      const double c = cost[i] + (nodes_[j] - nodes_[i]).norm();
      if (c < cost[j]) {
        cost[j] = c;
        previous[j] = i;
        open.emplace(c + (nodes_[to] - nodes_[j]).norm(), j);
      }
    }
  }
  if (!std::isfinite(cost[to])) return {};
  std::vector<int> path;
  for (int v = to; v >= 0; v = previous[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<double> GlobalGraph::distancesFrom(int from) const {
  const int n = static_cast<int>(nodes_.size());
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  if (from < 0 || from >= n) return cost;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[from] = 0.0;
  open.emplace(0.0, from);
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[i]) continue;  // stale entry
    for (int j : adjacency_[i]) {
      const double cj = c + (nodes_[j] - nodes_[i]).norm();
      if (cj < cost[j]) {
        cost[j] = cj;
        open.emplace(cj, j);
      }
    }
  }
  return cost;
}

int GlobalGraph::nearestWithin(const Vec3& p, double max_xy, double max_dz) const {
  int best = -1;
  double best2 = max_xy * max_xy;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (std::abs(nodes_[i].z() - p.z()) > max_dz) continue;
    const double d2 = (nodes_[i].head<2>() - p.head<2>()).squaredNorm();
    if (d2 <= best2) {
      best2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

int GlobalGraph::nearestWithin(const Vec3& p, double max_xy, double max_dz,
                               const std::function<bool(int)>& accept) const {
  std::vector<std::pair<double, int>> near;
  const double max2 = max_xy * max_xy;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (std::abs(nodes_[i].z() - p.z()) > max_dz) continue;
    const double d2 = (nodes_[i].head<2>() - p.head<2>()).squaredNorm();
    if (d2 <= max2) near.emplace_back(d2, static_cast<int>(i));
  }
  std::sort(near.begin(), near.end());
  for (const auto& [d2, i] : near) {
    if (accept(i)) return i;
  }
  return -1;
}

int GlobalGraph::nearest(const Vec3& p, double max_dz) const {
  int best = -1;
  int level = -1;  // the nearest within max_dz of p's height
  double best2 = std::numeric_limits<double>::infinity();
  double level2 = best2;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const double d2 = (nodes_[i] - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = static_cast<int>(i);
    }
    if (d2 < level2 && std::abs(nodes_[i].z() - p.z()) <= max_dz) {
      level2 = d2;
      level = static_cast<int>(i);
    }
  }
  return level >= 0 ? level : best;
}

}  // namespace gg::explore
