#include "gg/explore/coverage_meter.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <octomap/OcTree.h>

namespace gg::explore {
namespace {

// The world-frame centre of the map voxel holding `p`, and its key packed into 48 bits.
std::uint64_t voxelOf(const map::OccupancyMap& map, const Vec3& p, Vec3* centre) {
  const octomap::OcTree& tree = *map.octree();
  const Vec3 l = map.toLocal(p);
  // The classifier's key arithmetic (double precision, map frame).
  const octomap::OcTreeKey k(tree.coordToKey(l.x()), tree.coordToKey(l.y()),
                             tree.coordToKey(l.z()));
  *centre = map.toWorld(Vec3(tree.keyToCoord(k[0]), tree.keyToCoord(k[1]), tree.keyToCoord(k[2])));
  return (std::uint64_t{k[0]} << 32) | (std::uint64_t{k[1]} << 16) | std::uint64_t{k[2]};
}

// The change-record tile (OccupancyMap::packTile) of a key packed by voxelOf().
std::uint32_t tileOfVoxel(std::uint64_t voxel) {
  const auto kx = static_cast<unsigned>(voxel >> 32) & 0xffffu;
  const auto ky = static_cast<unsigned>(voxel >> 16) & 0xffffu;
  return map::OccupancyMap::packTile(kx >> map::OccupancyMap::kTileShift,
                                     ky >> map::OccupancyMap::kTileShift);
}

// Groups (tile, probe) pairs by tile: `order` receives the probes tile by tile, and the tiles'
// [begin, end) ranges into it are written through `range`.
template <typename Range>
void groupByTile(std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                 const std::vector<std::uint32_t>& tiles, std::vector<std::uint32_t>& order,
                 Range range) {
  std::sort(pairs.begin(), pairs.end());
  order.clear();
  std::size_t p = 0;
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const auto begin = static_cast<std::uint32_t>(order.size());
    for (; p < pairs.size() && pairs[p].first == tiles[t]; ++p) order.push_back(pairs[p].second);
    range(t, begin, static_cast<std::uint32_t>(order.size()));
  }
}

}  // namespace

CoverageMeter::CoverageMeter(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                             const map::RobotConfig& robot, const map::OccupancyMap& map)
    : grid_(&truth.grid()), footprint_radius_(robot.footprintRadius()), bounds_(truth.bounds()) {
  const double res = map.resolution();
  column_area_m2_ = truth.resolution() * truth.resolution();
  column_first_ = floor.column_first;
  next_in_column_ = floor.next_in_column;
  sensor_height_ = robot.sensor_height;
  layer_gap_ = floor.layer_gap;
  // Counted, then multiplied: observed_m2 is a count times the cell area too, so a storey seen
  // whole has a fraction of exactly 1.
  std::vector<std::size_t> storey_cells(floor.storeys.size(), 0);
  std::unordered_map<std::uint64_t, std::uint32_t> sensor_index, floor_index;
  // Each new probe's change-record tile, from the key that found it (grouped below).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> sensor_pairs, floor_pairs;
  for (const world::FloorCell& cell : floor.cells) {
    cell_ground_.push_back(cell.ground);
    storey_cells[cell.storey] += 1;
    const Vec2 xy = truth.grid().cellCenter(world::Index3(cell.i, cell.j, 0)).head<2>();
    // The map's quantised ground (ground_level.h), as the robot's classifier sees it.
    const double ground = map.groundLevel(cell.ground);
    Vec3 centre;
    const std::uint64_t s =
        voxelOf(map, Vec3(xy.x(), xy.y(), ground + robot.sensor_height), &centre);
    // A sensor probe counts cells of one storey (the key's top 16 bits are free).
    const std::uint64_t sk = s | (static_cast<std::uint64_t>(cell.storey) << 48);
    const auto [si, s_new] =
        sensor_index.try_emplace(sk, static_cast<std::uint32_t>(sensor_probes_.size()));
    if (s_new) {
      sensor_pairs.emplace_back(tileOfVoxel(s), si->second);
      sensor_probes_.push_back({centre, 0, cell.storey});
    }
    ++sensor_probes_[si->second].columns;
    const std::uint64_t f = voxelOf(map, Vec3(xy.x(), xy.y(), ground - 0.5 * res), &centre);
    const auto [fi, f_new] =
        floor_index.try_emplace(f, static_cast<std::uint32_t>(floor_probes_.size()));
    if (f_new) {
      floor_pairs.emplace_back(tileOfVoxel(f), fi->second);
      floor_probes_.push_back(centre);
    }
    floor_probe_.push_back(fi->second);
  }
  for (const std::size_t n : storey_cells) {
    storey_reachable_m2_.push_back(column_area_m2_ * static_cast<double>(n));
  }
  driven_.assign(floor_probe_.size(), 0);
  observed_per_storey_.assign(floor.storeys.size(), 0);
  sensor_known_.assign(sensor_probes_.size(), 0);
  floor_known_.assign(floor_probes_.size(), 0);

  // The tiles: those of the probes and those that overlap the world bounds (known volume).
  std::vector<std::uint32_t> keys;
  for (const auto& [tile, probe] : sensor_pairs) keys.push_back(tile);
  for (const auto& [tile, probe] : floor_pairs) keys.push_back(tile);
  Vec3 centre;
  const std::uint32_t lo = tileOfVoxel(voxelOf(map, bounds_.min, &centre));
  const std::uint32_t hi = tileOfVoxel(voxelOf(map, bounds_.max, &centre));
  for (std::uint32_t tx = lo >> 16; tx <= (hi >> 16); ++tx) {
    for (std::uint32_t ty = lo & 0xffffu; ty <= (hi & 0xffffu); ++ty) {
      keys.push_back(map::OccupancyMap::packTile(tx, ty));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  tiles_.resize(keys.size());
  // Tile edges from one expression, so that neighbouring tiles share their edge exactly.
  const double tile_m = res * static_cast<double>(1u << map::OccupancyMap::kTileShift);
  const auto edge = [&](std::uint32_t t) {
    return (static_cast<double>(t) * tile_m) - 32768.0 * res;
  };
  for (std::size_t t = 0; t < keys.size(); ++t) {
    Tile& tile = tiles_[t];
    tile.key = keys[t];
    const std::uint32_t tx = keys[t] >> 16, ty = keys[t] & 0xffffu;
    const Vec3 a = map.toWorld(Vec3(edge(tx), edge(ty), 0.0));
    const Vec3 b = map.toWorld(Vec3(edge(tx + 1), edge(ty + 1), 0.0));
    tile.box.min =
        Vec3(std::max(a.x(), bounds_.min.x()), std::max(a.y(), bounds_.min.y()), bounds_.min.z());
    tile.box.max =
        Vec3(std::min(b.x(), bounds_.max.x()), std::min(b.y(), bounds_.max.y()), bounds_.max.z());
    tile.in_bounds = tile.box.min.x() < tile.box.max.x() && tile.box.min.y() < tile.box.max.y();
  }
  groupByTile(sensor_pairs, keys, tile_sensor_, [this](std::size_t t, auto b, auto e) {
    tiles_[t].sensor_begin = b;
    tiles_[t].sensor_end = e;
  });
  groupByTile(floor_pairs, keys, tile_floor_, [this](std::size_t t, auto b, auto e) {
    tiles_[t].floor_begin = b;
    tiles_[t].floor_end = e;
  });
  tile_known_m3_.assign(tiles_.size(), 0.0);
}

void CoverageMeter::markDrivenOver(const Vec3& p) {
  const double r = footprint_radius_;
  const double res = grid_->resolution();
  const auto lo = grid_->localIndex(Vec3(p.x() - r, p.y() - r, bounds_.min.z() + 0.5 * res));
  const auto hi = grid_->localIndex(Vec3(p.x() + r, p.y() + r, bounds_.min.z() + 0.5 * res));
  const world::Index3 a = lo ? *lo : world::Index3::Zero();
  const world::Index3 b = hi ? *hi : grid_->dims() - world::Index3::Ones();
  for (int j = std::max(0, a.y()); j <= b.y(); ++j) {
    for (int i = std::max(0, a.x()); i <= b.x(); ++i) {
      const std::size_t id = static_cast<std::size_t>(j) * grid_->dims().x() + i;
      if (id >= column_first_.size() || column_first_[id] < 0) continue;
      const Vec2 c = grid_->cellCenter(world::Index3(i, j, 0)).head<2>();
      if ((c - p.head<2>()).squaredNorm() > r * r) continue;
      // The column's cell on the ground the robot stands on (a deck above or below is another).
      const double ground = p.z() - sensor_height_;
      for (std::int32_t k = column_first_[id]; k >= 0; k = next_in_column_[k]) {
        if (std::abs(cell_ground_[k] - ground) < layer_gap_) driven_[k] = 1;
      }
    }
  }
}

void CoverageMeter::measureTile(const map::OccupancyMap& map, std::size_t t) const {
  const Tile& tile = tiles_[t];
  for (std::uint32_t i = tile.sensor_begin; i < tile.sensor_end; ++i) {
    const std::uint32_t k = tile_sensor_[i];
    if (sensor_known_[k] == 0 && map.cellState(sensor_probes_[k].point) != CellState::kUnknown) {
      sensor_known_[k] = 1;
      observed_columns_ += sensor_probes_[k].columns;
      observed_per_storey_[sensor_probes_[k].storey] += sensor_probes_[k].columns;
    }
  }
  for (std::uint32_t i = tile.floor_begin; i < tile.floor_end; ++i) {
    const std::uint32_t k = tile_floor_[i];
    if (floor_known_[k] == 0)
      floor_known_[k] = map.cellState(floor_probes_[k]) != CellState::kUnknown;
  }
  tile_known_m3_[t] = tile.in_bounds ? map.knownVolume(tile.box).known() : 0.0;
}

Coverage CoverageMeter::measure(const map::OccupancyMap& map) const {
  Coverage out;
  out.reachable_m2 = column_area_m2_ * static_cast<double>(floor_probe_.size());
  if (&map != measured_ || map.forgetRevision() != forget_revision_) {
    std::fill(sensor_known_.begin(), sensor_known_.end(), 0);
    std::fill(floor_known_.begin(), floor_known_.end(), 0);
    observed_columns_ = 0;
    std::fill(observed_per_storey_.begin(), observed_per_storey_.end(), 0);
    measured_ = &map;
    forget_revision_ = map.forgetRevision();
    for (std::size_t t = 0; t < tiles_.size(); ++t) measureTile(map, t);
  } else {
    map.changedTiles(revision_, changed_);
    for (const std::uint32_t key : changed_) {
      const auto it = std::lower_bound(tiles_.begin(), tiles_.end(), key,
                                       [](const Tile& t, std::uint32_t k) { return t.key < k; });
      if (it != tiles_.end() && it->key == key) measureTile(map, it - tiles_.begin());
    }
  }
  revision_ = map.revision();
  out.observed_m2 = column_area_m2_ * static_cast<double>(observed_columns_);
  std::size_t floor_columns = 0;
  for (std::size_t c = 0; c < floor_probe_.size(); ++c) {
    floor_columns += (floor_known_[floor_probe_[c]] | driven_[c]) != 0;
  }
  out.floor_m2 = column_area_m2_ * static_cast<double>(floor_columns);
  for (const double v : tile_known_m3_) out.explored_volume_m3 += v;
  out.storeys.resize(storey_reachable_m2_.size());
  for (std::size_t k = 0; k < out.storeys.size(); ++k) {
    out.storeys[k].reachable_m2 = storey_reachable_m2_[k];
    out.storeys[k].observed_m2 = column_area_m2_ * static_cast<double>(observed_per_storey_[k]);
  }
  return out;
}

double graphReach(const world::GroundTruth& truth, const world::FloorAnalysis& floor,
                  const std::vector<Vec3>& nodes, double sensor_height, double step,
                  double radius) {
  if (floor.reachable_cells == 0 || !(radius > 0.0)) return 0.0;
  // Node grounds bucketed by x/y cells of `radius`, so each column looks at 3 x 3 buckets.
  std::unordered_map<std::int64_t, std::vector<Vec3>> buckets;
  // Packed in unsigned arithmetic: cell indices are negative left of and below the origin.
  const auto key = [radius](double x, double y) {
    const auto ix = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(x / radius)));
    const auto iy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(y / radius)));
    return static_cast<std::int64_t>((ix << 32) ^ (iy & 0xffffffffu));
  };
  for (const Vec3& n : nodes) {
    buckets[key(n.x(), n.y())].push_back(n - Vec3(0.0, 0.0, sensor_height));
  }
  std::size_t reached = 0;
  for (const world::FloorCell& cell : floor.cells) {
    const Vec2 xy = truth.grid().cellCenter(world::Index3(cell.i, cell.j, 0)).head<2>();
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx) {
      for (int dy = -1; dy <= 1 && !hit; ++dy) {
        const auto it = buckets.find(key(xy.x() + dx * radius, xy.y() + dy * radius));
        if (it == buckets.end()) continue;
        for (const Vec3& g : it->second) {
          if ((g.head<2>() - xy).norm() <= radius && std::abs(g.z() - cell.ground) <= step) {
            hit = true;
            break;
          }
        }
      }
    }
    if (hit) ++reached;
  }
  return static_cast<double>(reached) / floor.reachable_cells;
}

}  // namespace gg::explore
