#include "gg/explore/frontiers.h"

#include <algorithm>
#include <cmath>

namespace gg::explore {

Frontiers::Frontiers(double lattice, double clean_radius)
    : lattice_(lattice), clean_radius_(clean_radius) {}

std::int64_t Frontiers::key(const Vec3& p) const {
  const auto axis = [this](double v) {
    return static_cast<std::int64_t>(std::llround(v / lattice_)) + (std::int64_t{1} << 30);
  };
  return (axis(p.x()) << 31) | axis(p.y());
}

bool Frontiers::isFrontier(const map::OccupancyMap& map, const Vec3& p) const {
  if (map.cellState(p) != CellState::kUnknown) return false;
  const double r = map.resolution();
  bool free = false;
  for (const Vec2& d : {Vec2(r, 0.0), Vec2(-r, 0.0), Vec2(0.0, r), Vec2(0.0, -r)}) {
    const CellState s = map.cellState(p + Vec3(d.x(), d.y(), 0.0));
    if (s == CellState::kOccupied) return false;
    free = free || s == CellState::kFree;
  }
  return free;
}

std::pair<std::int64_t, std::int64_t> Frontiers::edgeKey(const Vec3& p) const {
  return {key(p), static_cast<std::int64_t>(std::llround(p.z() - edge_shape_.sensor_height))};
}

bool Frontiers::withinClean(const Vec3& a, const Vec3& b) const {
  return (a - b).head<2>().squaredNorm() <= clean_radius_ * clean_radius_ &&
         std::abs(a.z() - b.z()) <= kCleanDz;
}

bool Frontiers::nearCleaned(const Vec3& p) const {
  return std::any_of(cleaned_.begin(), cleaned_.end(),
                     [&](const Vec3& c) { return withinClean(c, p); });
}

void Frontiers::update(const map::OccupancyMap& map, const Vec3& center, const Vec2& half,
                       int iteration) {
  // A frontier that is no longer one is dropped; its cell may find another voxel below.
  for (auto it = frontiers_.begin(); it != frontiers_.end();) {
    it = isFrontier(map, it->second.position) ? std::next(it) : frontiers_.erase(it);
  }
  for (auto it = floor_edges_.begin(); it != floor_edges_.end();) {
    it =
        isFloorEdge(map, it->second.position, edge_shape_) ? std::next(it) : floor_edges_.erase(it);
  }
  const int nx = static_cast<int>(std::floor(half.x() / lattice_));
  const int ny = static_cast<int>(std::floor(half.y() / lattice_));
  const double x0 = std::round(center.x() / lattice_) * lattice_;
  const double y0 = std::round(center.y() / lattice_) * lattice_;
  // A lattice cell holds a frontier when one of its map voxels is one (a thin free/unknown
  // boundary would slip between lattice points otherwise); the first such voxel represents it.
  const double r = map.resolution();
  const int sub = std::max(1, static_cast<int>(std::ceil(lattice_ / r)));
  for (int j = -ny; j <= ny; ++j) {
    for (int i = -nx; i <= nx; ++i) {
      const Vec3 c(x0 + i * lattice_, y0 + j * lattice_, center.z());
      if (frontiers_.count(key(c)) > 0 || nearCleaned(c)) continue;
      for (int v = 0; v < sub * sub; ++v) {
        const Vec3 p = c + Vec3((v % sub + 0.5) * lattice_ / sub - 0.5 * lattice_,
                                (v / sub + 0.5) * lattice_ / sub - 0.5 * lattice_, 0.0);
        if (isFrontier(map, p)) {
          frontiers_.emplace(key(c), Frontier{p, iteration});
          break;
        }
      }
    }
  }
}

void Frontiers::addFloorEdges(const map::OccupancyMap& map, const Vec3& center, double ground,
                              const Vec2& half, double dz, const FloorEdgeShape& shape,
                              const std::function<bool(const Vec3&)>& stands, int iteration) {
  edge_shape_ = shape;
  const Vec2 c = center.head<2>();
  findFloorEdges(map, c - half, c + half, ground - dz, ground + dz, ground, shape,
                 [&](const Vec3& p) {
                   const auto k = edgeKey(p);
                   if (floor_edges_.count(k) > 0 || nearCleaned(p) || !stands(p)) return;
                   floor_edges_.emplace(k, Frontier{p, iteration, true});
                 });
}

std::size_t Frontiers::clean(const Vec3& p) {
  cleaned_.push_back(p);
  const std::size_t before = size();
  const auto near = [&](const Frontier& f) { return withinClean(f.position, p); };
  for (auto it = frontiers_.begin(); it != frontiers_.end();) {
    it = near(it->second) ? frontiers_.erase(it) : std::next(it);
  }
  for (auto it = floor_edges_.begin(); it != floor_edges_.end();) {
    it = near(it->second) ? floor_edges_.erase(it) : std::next(it);
  }
  return before - size();
}

std::size_t Frontiers::neighbours(const Vec2& p, double radius) const {
  const double r2 = radius * radius;
  std::size_t n = 0;
  const auto count = [&](const Frontier& f) {
    const double d2 = (f.position.head<2>() - p).squaredNorm();
    if (d2 > 0.0 && d2 <= r2) ++n;
  };
  for (const auto& [k, f] : frontiers_) count(f);
  for (const auto& [k, f] : floor_edges_) count(f);
  return n;
}

std::vector<std::vector<int>> Frontiers::clusters(const std::vector<Frontier>& frontiers,
                                                  double link) {
  // Union-find over the pairs within `link`; a few hundred frontiers, so all pairs.
  const int n = static_cast<int>(frontiers.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  const auto root = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double l2 = link * link;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Vec2 d = frontiers[i].position.head<2>() - frontiers[j].position.head<2>();
      if (d.squaredNorm() <= l2) parent[root(j)] = root(i);
    }
  }
  std::vector<std::vector<int>> out;
  std::vector<int> slot(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[slot[r]].push_back(i);
  }
  return out;
}

bool Frontiers::visible(const map::OccupancyMap& map, const Vec3& from, const Vec3& f) {
  // Samples at half a voxel: a wall a voxel thick cannot fall between two of them.
  const double step = 0.5 * map.resolution();
  const Vec3 d = f - from;
  const int n = static_cast<int>(std::ceil(d.norm() / step));
  for (int i = 1; i < n; ++i) {
    if (map.cellState(from + d * (static_cast<double>(i) / n)) == CellState::kOccupied) {
      return false;
    }
  }
  return true;
}

std::vector<Frontiers::Frontier> Frontiers::list() const {
  std::vector<Frontier> out;
  for (const auto& [k, f] : frontiers_) out.push_back(f);
  for (const auto& [k, f] : floor_edges_) out.push_back(f);
  std::stable_sort(out.begin(), out.end(),
                   [](const Frontier& a, const Frontier& b) { return a.iteration > b.iteration; });
  return out;
}

}  // namespace gg::explore
