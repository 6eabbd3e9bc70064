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
#include "gg/map/terrain_evidence.h"

namespace gg::map {

namespace detail {
class ChangeTiles;
class InnerUpdater;
class ScanIntegrator;
}  // namespace detail

/// Known volume inside a box, split by state (m^3).
struct KnownVolume {
  double free = 0.0;
  double occupied = 0.0;
  double known() const { return free + occupied; }
};

/// The robot's belief: an octomap::OcTree configured from MapConfig.
///
/// **Frames.** OctoMap addresses cells with 16-bit keys (+-32768 cells: +-9.8 km at 0.3 m) and
/// float coordinates, so a map far from the origin (UTM coordinates, a building at 10 km) would
/// silently drop every scan. The octree therefore lives in a *map frame*: world coordinates
/// minus `frameOrigin()`, an integer multiple of the resolution chosen at load (see
/// chooseFrameOrigin), so the cell grid in world coordinates is the same as with a zero origin.
/// Every method of this class takes and returns world coordinates; only octree() and the key
/// helpers are in the map frame. Code that walks the octree converts with toLocal()/toWorld().
///
/// The octree is held in a shared_ptr so that FCL can share it without copying (see
/// RobotCollision). insertScan() remembers which voxels are clamped free or occupied, where
/// further misses or hits change nothing; code that writes octree() directly must call
/// invalidateCache() afterwards (copies of a map share the tree and this memory).
///
/// Thread safety: const queries may run concurrently with each other, never with a write
/// (OctoMap's writes are not thread safe).
class OccupancyMap {
 public:
  using Config = MapConfig;

  /// @param[in] frame_origin world position of the map frame's origin; it is rounded to the
  ///            nearest multiple of the resolution on each axis.
  /// @throws ConfigError when the config is invalid or the origin is not finite.
  explicit OccupancyMap(const MapConfig& config, const Vec3& frame_origin = Vec3::Zero());

  /// Loads an octree file (.bt or .ot holding an OcTree) as the map; the file's resolution
  /// replaces config.resolution. `frame_origin` is the world position of the file's origin (a
  /// map written by writeBinary() in a shifted frame). @throws InputError naming the file and
  /// the problem, ConfigError for a non-finite origin.
  static OccupancyMap fromFile(const std::string& path, MapConfig config,
                               const Vec3& frame_origin = Vec3::Zero());

  const MapConfig& config() const { return config_; }
  double resolution() const { return config_.resolution; }
  /// The octree, in the map frame (see the class comment). Writers must call invalidateCache().
  const std::shared_ptr<octomap::OcTree>& octree() const { return tree_; }

  /// World position of the map frame's origin (a multiple of the resolution).
  const Vec3& frameOrigin() const { return origin_; }
  Vec3 toLocal(const Vec3& world) const { return world - origin_; }
  Vec3 toWorld(const Vec3& local) const { return local + origin_; }
  /// Half extent (m) around the frame origin that the octree can address on every axis.
  double addressableHalfExtent() const;
  /// True when the octree can address the world point.
  bool addressable(const Vec3& world) const;

  /// The map's quantised ground for a floor surface at world height `surface_z`: the top face
  /// of the voxel holding the surface (gg::map::groundLevel in ground_level.h, the one
  /// definition of ground height shared by classifier, footprint, sensor placement and start).
  double groundLevel(double surface_z) const;

  /// Integrates one scan (world-frame points, sensor origin), with exactly the result of
  /// OctoMap's insertPointCloud(cloud, origin, max_range, lazy_eval, discretize), only faster
  /// (see setFastInsert). Points farther than max_range carve free space up to max_range and
  /// mark nothing occupied, so a simulated LiDAR reports a miss as a point beyond max_range. Inner
  /// nodes are updated before returning unless `update_inner` is false: cellState() (leaf lookups)
  /// is then exact at once, but FCL, which prunes its descent on inner values, needs updateInner()
  /// before the next collision query. An exploration loop defers it over the scans between two
  /// plans (a whole-tree pass per scan was its largest cost).
  void insertScan(const std::vector<Vec3>& points, const Vec3& origin, bool update_inner = true);
  /// Chooses how insertScan() integrates: the fast path (default) or OctoMap's own
  /// insertPointCloud(cloud, origin, max_range, lazy_eval, discretize), the reference that the
  /// fast path reproduces bit for bit (same nodes, same log-odds) and is tested against.
  void setFastInsert(bool enabled) { fast_insert_ = enabled; }
  bool fastInsert() const { return fast_insert_; }
  /// Forgets which voxels insertScan() knows to be clamped and which ones updateInner() must
  /// refresh (the next refresh is a whole-tree pass); required after any write to the octree that
  /// does not go through this class. Writes that change the tree's node count or probability
  /// parameters are also detected, but value-only writes are not.
  void invalidateCache();

  /// Refreshes the inner nodes after insertScan(..., false) or setCells(..., false): only the
  /// ancestors of the voxels written since the last refresh, with exactly the values of OctoMap's
  /// whole-tree updateInnerOccupancy() (which it falls back to after invalidateCache()). Cheap
  /// when nothing is pending.
  void updateInner();
  /// True while writes without the inner update are pending.
  bool innerPending() const;

  /// Forces cells to a state (kUnknown deletes them); used for ground contact and tests.
  /// `update_inner` as for insertScan().
  void setCells(const std::vector<Vec3>& points, CellState state, bool update_inner = true);

  /// Records in the terrain evidence that the body of a robot standing on ground `ground_z`
  /// (world) is free over every evidence cell whose square the disc of `radius` around `xy`
  /// (world) overlaps (touching is no overlap): a pass at ground_z + `height` over each, as a
  /// ray there would leave. The ground truth refuses a pose whose body overlaps a solid cell of
  /// the same grid, so a pose the robot stands on proves those cells free. Used by
  /// insertRobotFootprint with MapConfig::exact_footprint; a no-op without terrain evidence.
  void insertFootprintPass(const Vec2& xy, double radius, double ground_z, double height,
                           double sensor_z);

  /// State of the voxel containing p; points outside the addressable octree are unknown.
  CellState cellState(const Vec3& p) const;
  /// State of the voxel with the given key.
  CellState cellState(const octomap::OcTreeKey& key) const;

  /// Known free and occupied volume inside the box, with pruned leaves clipped to the box.
  KnownVolume knownVolume(const Aabb& box) const;

  /// Writes the octree as a .bt file; the file appears only when complete (temporary name +
  /// rename). With a zero frame origin (every map that fits OctoMap's key range around the world
  /// origin) the file is in world coordinates. A map in a shifted frame cannot be written in
  /// world coordinates (the keys would overflow), so it is written in the map frame and
  /// `<path>.frame.yaml` records the origin to add; any stale such file is removed otherwise.
  /// @return true when the file is in world coordinates.
  /// @throws InputError naming the path when it cannot be written.
  bool writeBinary(const std::string& path) const;

  /// Monotonic counter that changes on every write, for caches keyed on the map content.
  std::uint64_t revision() const { return revision_; }
  /// Counter that changes whenever a known voxel may have become unknown: setCells(kUnknown) and
  /// invalidateCache() (writes from outside). insertScan() never forgets a voxel, so a cache of
  /// known voxels stays exact while this is unchanged.
  std::uint64_t forgetRevision() const { return forget_revision_; }

  /// Key bits dropped to form the x/y tiles of changedTiles(): tile (tx, ty) holds every voxel
  /// whose key k has k[0] >> kTileShift == tx and k[1] >> kTileShift == ty, at any height.
  static constexpr unsigned kTileShift = 4;
  /// Packs a tile of changedTiles().
  static std::uint32_t packTile(unsigned tx, unsigned ty) { return (tx << 16) | ty; }
  /// The tiles (packed, ascending) that hold a voxel whose state (unknown, free, occupied) was
  /// changed by insertScan() or setCells() after revision() was `since`. Exact for setCells()
  /// and the fast insertion; OctoMap's own insertion (setFastInsert(false)) marks the tiles of
  /// its rays' bounding box. Writes from outside the class are not recorded: invalidateCache()
  /// changes forgetRevision().
  void changedTiles(std::uint64_t since, std::vector<std::uint32_t>& out) const;
  /// The last revision at which a voxel in a tile meeting the world x/y box [lo, hi] changed
  /// state (as for changedTiles()), or the terrain evidence of a cell there changed; 0 when none
  /// did since construction.
  std::uint64_t lastChange(const Vec2& lo, const Vec2& hi) const;
  /// The evidence insertScan() records from the exact rays (MapConfig::terrain_resolution), in
  /// the map frame; null when the config records none (a map read from a file starts empty).
  const TerrainEvidence* terrain() const { return terrain_.get(); }

 private:
  // The reference insertion with MapConfig::keep_occupied (cloud and origin in the map frame).
  void insertKeepingOccupied(const octomap::Pointcloud& cloud, const octomap::point3d& origin);
  // Records the scan's rays in terrain_ (origin in the map frame) and stamps what changed.
  void insertTerrain(const std::vector<Vec3>& points, const Vec3& origin_local);
  // Stamps the tiles of the cells in terrain_changed_ with the next revision.
  void markTerrainChanged();

  MapConfig config_;
  Vec3 origin_ = Vec3::Zero();
  std::shared_ptr<octomap::OcTree> tree_;
  octomap::Pointcloud scratch_;  // reused by the reference insertion so that it does not allocate
  // The fast insertion's tables and clamped-voxel memory, shared by copies as the tree is.
  std::shared_ptr<detail::ScanIntegrator> integrator_;
  // The voxels written since the last inner refresh, shared by copies as the tree is.
  std::shared_ptr<detail::InnerUpdater> inner_;
  // The revision at which each x/y tile was last written, shared by copies as the tree is.
  std::shared_ptr<detail::ChangeTiles> changes_;
  // The terrain evidence and the tiles (as changes_) where it changed, shared by copies.
  std::shared_ptr<TerrainEvidence> terrain_;
  std::shared_ptr<detail::ChangeTiles> terrain_changes_;
  std::vector<TerrainEvidence::Index> terrain_changed_;  // reused by insertScan
  bool fast_insert_ = true;
  std::uint64_t revision_ = 0;
  std::uint64_t forget_revision_ = 0;
};

/// Writes an octree whose coordinates are world minus `frame_origin` as a .bt file (temporary
/// name + rename, nothing left behind on failure). A non-zero origin is recorded in
/// `<path>.frame.yaml`; with a zero origin a stale such file is removed.
/// @return true when the file is in world coordinates (zero origin).
/// @throws InputError naming the path when it cannot be written.
bool writeOctreeFile(const octomap::OcTree& tree, const Vec3& frame_origin,
                     const std::string& path);

/// The step of shifted frame origins: the smallest multiple of `resolution` that is a whole
/// number of metres (3 m at 0.3 m; the resolution itself if there is none below 10^4 cells), so
/// every grid anchored at the origin (map cells, hull down-sampling, ground-truth voxels) stays
/// aligned in the shifted frame and results are invariant under such shifts.
double frameQuantum(double resolution);

/// Chooses the map frame origin for a world: zero when the box, grown by the insertion range,
/// fits OctoMap's key range around the world origin (so maps near the origin are unchanged),
/// else the box centre rounded to a multiple of frameQuantum(resolution).
/// @throws InputError naming the box's extent and the limit when it cannot fit even then.
Vec3 chooseFrameOrigin(const Aabb& world_bounds, const MapConfig& config);

}  // namespace gg::map

#endif  // GG_MAP_OCCUPANCY_MAP_H_
