#ifndef GG_MAP_OCCUPANCY_MAP_H_
#define GG_MAP_OCCUPANCY_MAP_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "gg/common/cell_state.h"
#include "gg/common/types.h"
#include "gg/map/map_config.h"

namespace gg::map {

/// Known volume inside a box, split by state (m^3).
struct KnownVolume {
  double free = 0.0;
  double occupied = 0.0;
  double known() const { return free + occupied; }
};

/// The robot's belief: an octomap::OcTree configured from MapConfig.
///
/// The octree is held in a shared_ptr so that FCL can share it without copying (see
/// RobotCollision). Thread safety: const queries may run concurrently with each other, never with
/// a write (OctoMap's writes are not thread safe).
class OccupancyMap {
 public:
  using Config = MapConfig;

  /// @throws ConfigError when the config is invalid.
  explicit OccupancyMap(const MapConfig& config);

  /// Loads an octree file (.bt or .ot holding an OcTree) as the map; the file's resolution
  /// replaces config.resolution. @throws InputError naming the file and the problem.
  static OccupancyMap fromFile(const std::string& path, MapConfig config);

  const MapConfig& config() const { return config_; }
  double resolution() const { return config_.resolution; }
  const std::shared_ptr<octomap::OcTree>& octree() const { return tree_; }

  /// Integrates one scan (world-frame points, sensor origin). Points farther than max_range
  /// carve free space up to max_range and mark nothing occupied, so a simulated LiDAR reports a
  /// miss as a point beyond max_range. Inner nodes are updated before returning.
  void insertScan(const std::vector<Vec3>& points, const Vec3& origin);

  /// Forces cells to a state (kUnknown deletes them); used for ground contact and tests.
  void setCells(const std::vector<Vec3>& points, CellState state);

  /// State of the voxel containing p; points outside the addressable octree are unknown.
  CellState cellState(const Vec3& p) const;
  /// State of the voxel with the given key.
  CellState cellState(const octomap::OcTreeKey& key) const;

  /// Known free and occupied volume inside the box, with pruned leaves clipped to the box.
  KnownVolume knownVolume(const Aabb& box) const;

  /// Monotonic counter that changes on every write, for caches keyed on the map content.
  std::uint64_t revision() const { return revision_; }

 private:
  MapConfig config_;
  std::shared_ptr<octomap::OcTree> tree_;
  octomap::Pointcloud scratch_;  // reused by insertScan so that scans do not allocate
  std::uint64_t revision_ = 0;
};

}  // namespace gg::map

#endif  // GG_MAP_OCCUPANCY_MAP_H_
