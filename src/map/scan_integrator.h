#ifndef GG_MAP_SCAN_INTEGRATOR_H_
#define GG_MAP_SCAN_INTEGRATOR_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "inner_updater.h"
#include <octomap/OcTree.h>

#include "gg/common/cell_state.h"
#include "gg/common/types.h"

namespace gg::map::detail {

class ChangeTiles;

/// Inserts scans into an octree with exactly the result of OctoMap 1.9.7's
/// `insertPointCloud(cloud, origin, max_range, lazy_eval=true, discretize=true)`, only faster.
///
/// OctoMap collects the ray keys of a scan in hash sets (a heap node per key) and then searches
/// the tree from the root for every distinct key, although most of them are free voxels that
/// earlier scans already clamped, where `updateNode` finds the leaf and changes nothing. This
/// class walks the same rays (OctoMap's DDA with its arithmetic, see forEachRayKey), remembers
/// per voxel key whether the tree's node covering it is clamped free (log-odds <= the lower
/// clamping threshold) or clamped occupied (>= the upper one), and deduplicates the remaining
/// keys with reusable tables. OctoMap's updateNode early-aborts on exactly the remembered
/// nodes (a miss on a clamped-free one, a hit on a clamped-occupied one), so those updates are
/// skipped without touching the tree; every other update has updateNode's effect (one descent
/// and its arithmetic when the leaf exists, updateNode itself otherwise).
///
/// The remembered states are exact while every write of the tree is reported: the scans
/// inserted here, noteSet() for single-key writes, and clear() for anything else. A node's value
/// changes only through writes of a key it covers (expanding and pruning copy values), so a
/// write of one key never changes the state of another. As a guard against unreported writes,
/// the remembered states are also dropped when the tree object, its node count or its
/// probability parameters differ from those after the last reported write.
///
/// The float and double expressions repeat OctoMap's, so the results are bit-identical as long
/// as the compiler evaluates both alike (IEEE, no contraction into fused multiply-adds, as in
/// the default x86-64 build); the map tests compare the trees node by node.
///
/// Memory: 200 bytes per touched 8x8x8-voxel block, under 0.4 byte per voxel; the per-scan
/// tables are reused, so scans do not allocate after warm-up. Not thread safe.
class ScanIntegrator {
 public:
  ScanIntegrator() = default;

  /// True when insert() applies to the tree: a miss lowers and a hit raises the log-odds, and
  /// no bounding box limits the update.
  static bool supports(const octomap::OcTree& tree);

  /// Inserts world points with the sensor at `origin_local` (map frame), converting each point
  /// to the map frame as `world - frame_origin` in double and then to float, as OccupancyMap's
  /// OctoMap path does. Every key the insertion writes (lazily) is reported to `written`, and
  /// the tile of every voxel whose state (unknown, free, occupied) it changes is stamped with
  /// `stamp` in `changes`. With `keep_occupied`, misses skip voxels that are occupied
  /// (MapConfig::keep_occupied).
  void insert(octomap::OcTree& tree, const std::vector<Vec3>& points_world,
              const Vec3& frame_origin, const octomap::point3d& origin_local, double max_range,
              InnerUpdater& written, ChangeTiles& changes, std::uint64_t stamp,
              bool keep_occupied = false);

  /// Drops the remembered states when the guard of the class comment fails; call it before
  /// writes that are reported with noteSet().
  void beginWrites(const octomap::OcTree& tree);
  /// Records that the key was just set to `state` (kFree: the lower clamping value, kOccupied:
  /// the upper one, kUnknown: deleted) by OccupancyMap::setCells.
  void noteSet(const octomap::OcTreeKey& key, CellState state);
  /// Records the tree's state after reported writes (see the class comment's guard).
  void noteWritesDone(const octomap::OcTree& tree);
  /// Forgets every remembered voxel state.
  void clear();

 private:
  // One 8x8x8 block of voxel bits; bit (x & 7) | (y & 7) << 3 of word (z & 7).
  struct Block {
    std::uint64_t free[8];  // the node covering the voxel is clamped free
    std::uint64_t occ[8];   // the node covering the voxel is clamped occupied
    std::uint64_t ray[8];   // the voxel is queued for a miss in this scan (when stamp matches)
    std::uint32_t stamp;
  };
  static constexpr std::uint64_t kNoKey = ~std::uint64_t{0};

  Block& block(const octomap::OcTreeKey& key);
  Block* findBlock(const octomap::OcTreeKey& key);
  void growBlocks();
  void queueMiss(unsigned x, unsigned y, unsigned z);
  // OctoMap's updateNode(key, hit, lazy_eval=true), with one descent where that suffices;
  // `changed` tells whether the voxel's state (unknown, free, occupied) changed. A miss with
  // `keep_occupied` leaves an occupied voxel as it is.
  static const octomap::OcTreeNode* update(octomap::OcTree& tree, const octomap::OcTreeKey& key,
                                           bool hit, bool keep_occupied, bool& changed);
  void resetEndpoints(std::size_t n);
  // Inserts the packed key into this scan's endpoint table; returns its slot index and sets
  // `inserted` when it was not there yet.
  std::size_t endpointSlot(std::uint64_t packed, bool& inserted);
  bool isOccupiedEndpoint(std::uint64_t packed) const;
  bool sameParameters(const octomap::OcTree& tree) const;

  // Open-addressing table from packed block coordinates to indices into blocks_.
  std::vector<std::uint64_t> block_keys_;
  std::vector<std::uint32_t> block_index_;
  std::vector<Block> blocks_;
  std::uint64_t memo_key_ = kNoKey;  // the last block looked up, since rays are coherent
  std::uint32_t memo_index_ = 0;
  std::uint32_t generation_ = 0;

  // This scan's distinct endpoint keys; a slot is live when its stamp is the generation.
  std::vector<std::uint64_t> end_keys_;
  std::vector<std::uint32_t> end_stamp_;
  std::vector<std::uint8_t> end_occupied_;

  std::vector<octomap::point3d> centres_;
  std::vector<octomap::OcTreeKey> misses_;
  std::vector<octomap::OcTreeKey> hits_;
  octomap::KeyRay ray_;  // only for rays that leave the key range (OctoMap warns about them)

  // The guard of the class comment: the tree and its state after the last reported write.
  const octomap::OcTree* tree_ = nullptr;
  std::size_t tree_size_ = 0;
  float clamp_min_ = 0.0F, clamp_max_ = 0.0F, miss_ = 0.0F, hit_ = 0.0F;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_SCAN_INTEGRATOR_H_
