#include "gg/gain/exploration_ranker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

#include "gg/gain/dtw.h"
#include "gg/gain/gain_factory.h"
#include "gg/gain/known_columns.h"
#include "gg/hull/hull_builder.h"

namespace gg::gain {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The bit pattern of a coordinate: equal keys are equal positions (the memo must be exact).
std::uint64_t bitsOf(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

ExplorationRanker::ExplorationRanker(const map::OccupancyMap& map, const GainConfig& config,
                                     const hull::HullConfig& hull_config)
    : ExplorationRanker(makeGainEvaluator(map, config), config, hull_config) {
  frame_origin_ = map.frameOrigin();
  map_ = &map;
}

ExplorationRanker::ExplorationRanker(std::unique_ptr<GainEvaluator> evaluator,
                                     const GainConfig& config, const hull::HullConfig& hull_config)
    : config_(config), hull_config_(hull_config), evaluator_(std::move(evaluator)) {
  config_.validate();
  hull_config_.validate();
  if (!evaluator_) throw std::invalid_argument("ExplorationRanker: no gain evaluator");
}

ExplorationRanker::~ExplorationRanker() = default;

void ExplorationRanker::setPreviousPath(const std::vector<Vec3>& path) {
  if (path.size() < 2) {
    direction_.reset();
    return;
  }
  setExplorationDirection((path.back() - path.front()).head<2>());
}

void ExplorationRanker::setExplorationDirection(const Vec2& direction) {
  const double n = direction.norm();
  if (!std::isfinite(n) || n <= 0.0) {
    direction_.reset();
    return;
  }
  direction_ = direction / n;
}

bool ExplorationRanker::adoptTreePaths(const ExplorationTree& tree, RankingResult* out) {
  // The tree's own shortest paths, if complete and well formed: every chain must reach the root
  // within n steps (no cycle), so the scores below always terminate.
  const std::size_t n = tree.nodes.size();
  if (tree.path_predecessor.size() != n) return false;
  const auto root = static_cast<std::size_t>(tree.root);
  if (tree.path_predecessor[root] != -1 || tree.nodes[root].cost_from_root != 0.0) return false;
  std::vector<char>& state = chain_state_;  // 0 unvisited, 1 reaches the root or is unreachable
  state.assign(n, 0);
  state[root] = 1;
  for (std::size_t v = 0; v < n; ++v) {
    std::size_t steps = 0;
    int u = static_cast<int>(v);
    while (state[static_cast<std::size_t>(u)] == 0) {
      const int p = tree.path_predecessor[static_cast<std::size_t>(u)];
      if (p < 0) {
        // Only an unreachable node (infinite cost) may lack a predecessor.
        if (std::isfinite(tree.nodes[static_cast<std::size_t>(u)].cost_from_root)) return false;
        break;
      }
      if (static_cast<std::size_t>(p) >= n || ++steps > n) return false;
      u = p;
    }
    for (int w = static_cast<int>(v); w >= 0 && state[static_cast<std::size_t>(w)] == 0;
         w = tree.path_predecessor[static_cast<std::size_t>(w)]) {
      state[static_cast<std::size_t>(w)] = 1;
    }
  }
  predecessor_ = tree.path_predecessor;
  out->path_length.resize(n);
  for (std::size_t v = 0; v < n; ++v) out->path_length[v] = tree.nodes[v].cost_from_root;
  return true;
}

void ExplorationRanker::shortestPaths(const ExplorationTree& tree, RankingResult* out) {
  if (adoptTreePaths(tree, out)) return;
  const std::size_t n = tree.nodes.size();
  if (adjacency_.size() < n) adjacency_.resize(n);
  for (std::size_t i = 0; i < n; ++i) adjacency_[i].clear();
  const auto link = [&](int a, int b) {
    if (a < 0 || b < 0 || a == b || static_cast<std::size_t>(a) >= n ||
        static_cast<std::size_t>(b) >= n) {
      return;  // malformed links are ignored
    }
    const double w = (tree.nodes[a].position - tree.nodes[b].position).norm();
    adjacency_[a].emplace_back(b, w);
    adjacency_[b].emplace_back(a, w);
  };
  for (const auto& e : tree.edges) link(e.first, e.second);
  for (std::size_t i = 0; i < n; ++i) link(tree.nodes[i].parent, static_cast<int>(i));
  out->path_length.assign(n, std::numeric_limits<double>::infinity());
  predecessor_.assign(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  out->path_length[static_cast<std::size_t>(tree.root)] = 0.0;
  queue.emplace(0.0, tree.root);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > out->path_length[static_cast<std::size_t>(u)]) continue;
    for (const auto& [w, len] : adjacency_[static_cast<std::size_t>(u)]) {
      const double nd = d + len;
      if (nd < out->path_length[static_cast<std::size_t>(w)]) {
        out->path_length[static_cast<std::size_t>(w)] = nd;
        predecessor_[static_cast<std::size_t>(w)] = u;
        queue.emplace(nd, w);
      }
    }
  }
}

void ExplorationRanker::densities(const ExplorationTree& tree) {
  // N = 1 + nodes within the surround range (the node itself included), by a sweep in x.
  const std::size_t n = tree.nodes.size();
  const double r = config_.ranking.surround_range_m;
  density_.assign(n, 1);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<int>(i);
  std::sort(order_.begin(), order_.end(), [&tree](int a, int b) {
    return tree.nodes[a].position.x() < tree.nodes[b].position.x();
  });
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = tree.nodes[order_[i]].position;
    ++density_[order_[i]];  // itself (DSVP's loop meets the vertex itself at distance 0)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3& q = tree.nodes[order_[j]].position;
      if (q.x() - p.x() >= r) break;
      if ((q - p).norm() < r) {
        ++density_[order_[i]];
        ++density_[order_[j]];
      }
    }
  }
}

const ExplorationTree& ExplorationRanker::inMapFrame(const ExplorationTree& tree) {
  if (frame_origin_.isZero()) return tree;
  // Hull sites are integer millimetres and the gains walk the octree, both in the map frame; the
  // ranking itself only uses differences of positions, so one translated copy serves all.
  local_tree_ = tree;
  for (TreeNode& n : local_tree_.nodes) n.position -= frame_origin_;
  for (ExpansionFailure& f : local_tree_.failures) f.position -= frame_origin_;
  return local_tree_;
}

bool ExplorationRanker::readKnownColumns(const Vec3& robot, const Aabb& window) {
  // One raster per solve: the planner ranks its graph many times in one solve (from
  // min_new_nodes_with_gain on), with the same root and the same map.
  if (known_valid_ && robot == known_robot_ && map_->revision() == known_revision_ &&
      map_->forgetRevision() == known_forget_revision_) {
    return false;
  }
  known_valid_ = true;
  known_robot_ = robot;
  known_revision_ = map_->revision();
  known_forget_revision_ = map_->forgetRevision();
  gain::readKnownColumns(*map_, robot.z(), window, &known_);
  ++known_.revision;
  // The wall candidates for withWalls(): the occupied columns' centres, listed once per raster.
  wall_columns_.clear();
  if (config_.hull_wall_radius_m > 0.0) {
    const double res = known_.resolution;
    std::size_t idx = 0;
    for (std::int64_t j = 0; j < known_.height; ++j) {
      for (std::int64_t i = 0; i < known_.width; ++i, ++idx) {
        if (known_.known[idx] != 2) continue;
        wall_columns_.emplace_back((static_cast<double>(known_.i0 + i) + 0.5) * res,
                                   (static_cast<double>(known_.j0 + j) + 0.5) * res);
      }
    }
  }
  // The columns by buckets of the radius, and no V_ch point seen yet: withWalls() marks the
  // columns near each new point once, as a solve's graph only grows between its rankings.
  for (auto& entry : wall_buckets_) entry.second.clear();
  for (std::size_t k = 0; k < wall_columns_.size(); ++k) {
    wall_buckets_[wallBucket(wall_columns_[k])].push_back(static_cast<std::uint32_t>(k));
  }
  wall_near_.assign(wall_columns_.size(), 0);
  wall_best_.clear();
  walls_nodes_seen_ = walls_failures_seen_ = 0;
  return true;
}

std::uint64_t ExplorationRanker::wallBucket(const Vec2& p) const {
  const double r = config_.hull_wall_radius_m;
  const auto ix = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(p.x() / r)));
  const auto iy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(p.y() / r)));
  return (ix << 32) ^ (iy & 0xffffffffu);
}

void ExplorationRanker::markWallsNear(const Vec2& p) {
  const double r = config_.hull_wall_radius_m;
  const double cell = hull_config_.downsample_cell;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const auto it = wall_buckets_.find(wallBucket(p + Vec2(dx * r, dy * r)));
      if (it == wall_buckets_.end()) continue;
      for (const std::uint32_t k : it->second) {
        const Vec2& c = wall_columns_[k];
        if (wall_near_[k] != 0 || (p - c).squaredNorm() > r * r) continue;
        wall_near_[k] = 1;
        // Of a hull cell's near wall columns only the one the hull's down-sampling would keep
        // joins V_ch (the smallest (x, y); hull_input.h), so the hull is the one all of them
        // give, from fewer points.
        const auto kx =
            static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(c.x() / cell)));
        const auto ky =
            static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(c.y() / cell)));
        const auto [best, inserted] = wall_best_.try_emplace((kx << 32) ^ (ky & 0xffffffffu), c);
        if (!inserted &&
            std::make_pair(c.x(), c.y()) < std::make_pair(best->second.x(), best->second.y())) {
          best->second = c;
        }
      }
    }
  }
}

const ExplorationTree& ExplorationRanker::withWalls(const ExplorationTree& tree, double z) {
  // The rankings of one solve see one growing graph: only the points added since the last
  // ranking are new. A tree that shrank, or whose last point seen is not where it was, is
  // another one (a new solve on the same map and root, as a benchmark's runs), and starts the
  // marks again.
  const bool same =
      tree.nodes.size() >= walls_nodes_seen_ && tree.failures.size() >= walls_failures_seen_ &&
      (walls_nodes_seen_ == 0 || tree.nodes[walls_nodes_seen_ - 1].position == walls_last_node_) &&
      (walls_failures_seen_ == 0 ||
       tree.failures[walls_failures_seen_ - 1].position == walls_last_failure_);
  if (!same) {
    std::fill(wall_near_.begin(), wall_near_.end(), 0);
    wall_best_.clear();
    walls_nodes_seen_ = walls_failures_seen_ = 0;
  }
  for (std::size_t k = walls_nodes_seen_; k < tree.nodes.size(); ++k) {
    markWallsNear(tree.nodes[k].position.head<2>());
  }
  for (std::size_t k = walls_failures_seen_; k < tree.failures.size(); ++k) {
    markWallsNear(tree.failures[k].position.head<2>());
  }
  walls_nodes_seen_ = tree.nodes.size();
  walls_failures_seen_ = tree.failures.size();
  if (walls_nodes_seen_ > 0) walls_last_node_ = tree.nodes.back().position;
  if (walls_failures_seen_ > 0) walls_last_failure_ = tree.failures.back().position;
  wall_tree_ = tree;
  for (const auto& entry : wall_best_) {
    ExpansionFailure wall;
    wall.position = Vec3(entry.second.x(), entry.second.y(), z);
    wall.label = PointLabel::kOccupied;
    wall_tree_.failures.push_back(wall);
  }
  return wall_tree_;
}

std::size_t ExplorationRanker::PositionHash::operator()(
    const std::array<std::uint64_t, 3>& k) const {
  std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ULL;
  h ^= k[1] + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  h ^= k[2] + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  return static_cast<std::size_t>(h);
}

RankingResult ExplorationRanker::rank(const ExplorationTree& world_tree) {
  const Clock::time_point t_start = Clock::now();
  const ExplorationTree& tree = inMapFrame(world_tree);
  RankingResult out;
  const std::size_t n = tree.nodes.size();
  if (n == 0 || tree.root < 0 || static_cast<std::size_t>(tree.root) >= n) return out;
  const Vec3 robot = tree.nodes[static_cast<std::size_t>(tree.root)].position;

  GainContext context;
  if (config_.clip_to_window) {
    Aabb window;
    window.min = robot - config_.window_half_extent_m;
    window.max = robot + config_.window_half_extent_m;
    context.window = window;
  }
  if (config_.method == GainMethod::kGraph) {
    const bool walls = config_.hull_wall_radius_m > 0.0;
    if (config_.known_cell_weight < 1.0 || walls) {
      if (map_ == nullptr || !context.window) {
        throw std::invalid_argument(
            "ExplorationRanker: known_cell_weight below 1 and hull_wall_radius_m above 0 need "
            "the map and the window");
      }
      // Timed as gain: the raster is the Graph Gain's one read of the map per iteration.
      const Clock::time_point t_known = Clock::now();
      if (readKnownColumns(robot, *context.window)) {
        known_read_ms_ = msSince(t_known);
        out.timings.known_ms = known_read_ms_;
        out.timings.gain_ms += known_read_ms_;
      }
      out.timings.known_raster_ms = known_read_ms_;
      if (config_.known_cell_weight < 1.0) context.known = &known_;
    }
    const Clock::time_point t0 = Clock::now();
    hull_ = hull::buildHull(walls ? withWalls(tree, robot.z()) : tree, hull_config_);
    out.hull_vertices = hull_.size();
    context.hull = &hull_;
    out.timings.hull_ms = msSince(t0);
  } else {
    hull_ = hull::LabeledPolygon();
  }

  const Clock::time_point t_gain = Clock::now();
  evaluator_->prepare(context);
  out.volumetric_gain.resize(n);
  const bool memo = config_.method == GainMethod::kUnknown && map_ != nullptr;
  if (memo && !(robot == memo_robot_ && map_->revision() == memo_revision_ &&
                map_->forgetRevision() == memo_forget_revision_)) {
    unknown_memo_.clear();
    memo_robot_ = robot;
    memo_revision_ = map_->revision();
    memo_forget_revision_ = map_->forgetRevision();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = tree.nodes[i].position;
    if (!memo) {
      out.volumetric_gain[i] = evaluator_->evaluate(p).volume_m3;
      continue;
    }
    const auto [it, fresh] =
        unknown_memo_.try_emplace({bitsOf(p.x()), bitsOf(p.y()), bitsOf(p.z())});
    if (fresh) it->second = evaluator_->evaluate(p).volume_m3;
    out.volumetric_gain[i] = it->second;
  }
  out.timings.gain_ms += msSince(t_gain);

  const Clock::time_point t_score = Clock::now();
  const RankingConfig& rc = config_.ranking;
  shortestPaths(tree, &out);
  densities(tree);
  out.exploration_gain.assign(n, 0.0);
  for (std::size_t v = 0; v < n; ++v) {
    const double length = out.path_length[v];
    if (static_cast<int>(v) == tree.root || !std::isfinite(length)) continue;
    double g = out.volumetric_gain[v];
    if ((tree.nodes[v].position - robot).norm() < rc.min_gain_range_m) g = 0.0;
    if (g > 0.0 && direction_) {
      // The path root -> v and its reference along the exploration direction.
      path_xy_.clear();
      for (int u = static_cast<int>(v); u >= 0; u = predecessor_[static_cast<std::size_t>(u)]) {
        path_xy_.push_back(tree.nodes[static_cast<std::size_t>(u)].position.head<2>());
      }
      std::reverse(path_xy_.begin(), path_xy_.end());
      const std::size_t count = path_xy_.size();
      const double spacing = length / static_cast<double>(count);
      reference_.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        reference_[i] = robot.head<2>() + *direction_ * (spacing * static_cast<double>(i + 1));
      }
      const double dtw = dtwDistance(path_xy_.data(), count, reference_.data(), count, &dtw_rows_);
      g /= branchSimilarityDivisor(dtw, rc.direction_coeff, rc.dtw_log_floor);
    }
    // A node at the root's position (zero path length) has no distance to degress by.
    g = length > 0.0 ? g * rc.degressive_coeff / length *
                           std::exp(rc.density_coeff * static_cast<double>(density_[v]))
                     : 0.0;
    out.exploration_gain[v] = g;
  }
  // Path scores, summed along the predecessor chains.
  out.score.assign(n, 0.0);
  for (std::size_t v = 0; v < n; ++v) {
    if (static_cast<int>(v) == tree.root || !std::isfinite(out.path_length[v])) continue;
    double s = 0.0;
    for (int u = static_cast<int>(v); u >= 0; u = predecessor_[static_cast<std::size_t>(u)]) {
      s += out.exploration_gain[static_cast<std::size_t>(u)];
    }
    out.score[v] = s;
    if (s > out.best_score) {
      out.best_score = s;
      out.best = static_cast<int>(v);
    }
  }
  if (out.best >= 0) {
    for (int u = out.best; u >= 0; u = predecessor_[static_cast<std::size_t>(u)]) {
      out.best_path.push_back(u);
    }
    std::reverse(out.best_path.begin(), out.best_path.end());
  }
  out.timings.score_ms = msSince(t_score);
  out.timings.total_ms = msSince(t_start);
  return out;
}

}  // namespace gg::gain
