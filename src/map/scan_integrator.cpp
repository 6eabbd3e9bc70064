#include "scan_integrator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "change_tiles.h"

#include "gg/map/ray_keys.h"

namespace gg::map::detail {
namespace {

// Block coordinates (a key divided by 8) take 13 bits per axis.
std::uint64_t blockKey(unsigned x, unsigned y, unsigned z) {
  return static_cast<std::uint64_t>(x >> 3) | static_cast<std::uint64_t>(y >> 3) << 13 |
         static_cast<std::uint64_t>(z >> 3) << 26;
}
std::uint64_t blockKey(const octomap::OcTreeKey& k) { return blockKey(k[0], k[1], k[2]); }

std::uint64_t packKey(const octomap::OcTreeKey& k) {
  return static_cast<std::uint64_t>(k[0]) | static_cast<std::uint64_t>(k[1]) << 16 |
         static_cast<std::uint64_t>(k[2]) << 32;
}

// A voxel's bit in its block: bit (x & 7) | (y & 7) << 3 of word z & 7.
std::uint64_t bitOf(unsigned x, unsigned y) { return std::uint64_t{1} << ((x & 7) | (y & 7) << 3); }
unsigned wordOf(const octomap::OcTreeKey& k) { return k[2] & 7U; }
std::uint64_t bitOf(const octomap::OcTreeKey& k) { return bitOf(k[0], k[1]); }

// Fibonacci hashing: the multiplication spreads neighbouring keys over the table.
std::size_t slotOf(std::uint64_t key, std::size_t mask) {
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 32) & mask;
}

// The keys of computeRayKeys(origin, end), in its order (map::walkRayKeys); ends outside the
// key range go to computeRayKeys itself, for its warning.
template <typename Visit>
void forEachRayKey(const octomap::OcTree& tree, const octomap::point3d& origin,
                   const octomap::point3d& end, octomap::KeyRay& fallback, Visit&& visit) {
  const auto walk = [&visit](unsigned x, unsigned y, unsigned z) {
    visit(x, y, z);
    return true;
  };
  if (walkRayKeys(tree, origin, end, walk) == RayWalk::kOutOfRange) {
    tree.computeRayKeys(origin, end, fallback);
  }
}

}  // namespace

bool ScanIntegrator::sameParameters(const octomap::OcTree& tree) const {
  return tree.getClampingThresMinLog() == clamp_min_ &&
         tree.getClampingThresMaxLog() == clamp_max_ && tree.getProbMissLog() == miss_ &&
         tree.getProbHitLog() == hit_;
}

bool ScanIntegrator::supports(const octomap::OcTree& tree) {
  // The skipped updates are OctoMap's early aborts only for a miss that lowers the log-odds
  // and a hit that raises them; a bounding box takes another branch of computeUpdate.
  return tree.getProbMissLog() <= 0.0F && tree.getProbHitLog() >= 0.0F && !tree.bbxSet();
}

void ScanIntegrator::beginWrites(const octomap::OcTree& tree) {
  if (&tree != tree_ || tree.size() != tree_size_ || !sameParameters(tree)) clear();
}

void ScanIntegrator::clear() {
  std::fill(block_keys_.begin(), block_keys_.end(), kNoKey);
  blocks_.clear();
  memo_key_ = kNoKey;
}

void ScanIntegrator::noteWritesDone(const octomap::OcTree& tree) {
  tree_ = &tree;
  tree_size_ = tree.size();
  clamp_min_ = tree.getClampingThresMinLog();
  clamp_max_ = tree.getClampingThresMaxLog();
  miss_ = tree.getProbMissLog();
  hit_ = tree.getProbHitLog();
}

ScanIntegrator::Block* ScanIntegrator::findBlock(const octomap::OcTreeKey& key) {
  const std::uint64_t bk = blockKey(key);
  if (bk == memo_key_) return &blocks_[memo_index_];
  if (block_keys_.empty()) return nullptr;
  const std::size_t mask = block_keys_.size() - 1;
  for (std::size_t s = slotOf(bk, mask);; s = (s + 1) & mask) {
    if (block_keys_[s] == kNoKey) return nullptr;
    if (block_keys_[s] == bk) {
      memo_key_ = bk;
      memo_index_ = block_index_[s];
      return &blocks_[memo_index_];
    }
  }
}

ScanIntegrator::Block& ScanIntegrator::block(const octomap::OcTreeKey& key) {
  const std::uint64_t bk = blockKey(key);
  if (bk == memo_key_) return blocks_[memo_index_];
  // The table is kept at most half full, so that probe sequences stay short.
  if (2 * (blocks_.size() + 1) > block_keys_.size()) growBlocks();
  const std::size_t mask = block_keys_.size() - 1;
  std::size_t s = slotOf(bk, mask);
  while (block_keys_[s] != kNoKey && block_keys_[s] != bk) s = (s + 1) & mask;
  if (block_keys_[s] == kNoKey) {
    block_keys_[s] = bk;
    block_index_[s] = static_cast<std::uint32_t>(blocks_.size());
    blocks_.push_back(Block{});  // value-initialised: all bits clear, stamp 0
  }
  memo_key_ = bk;
  memo_index_ = block_index_[s];
  return blocks_[memo_index_];
}

void ScanIntegrator::growBlocks() {
  const std::size_t cap = std::max<std::size_t>(1024, 2 * block_keys_.size());
  std::vector<std::uint64_t> keys(cap, kNoKey);
  std::vector<std::uint32_t> index(cap, 0);
  const std::size_t mask = cap - 1;
  for (std::size_t i = 0; i < block_keys_.size(); ++i) {
    if (block_keys_[i] == kNoKey) continue;
    std::size_t s = slotOf(block_keys_[i], mask);
    while (keys[s] != kNoKey) s = (s + 1) & mask;
    keys[s] = block_keys_[i];
    index[s] = block_index_[i];
  }
  block_keys_.swap(keys);
  block_index_.swap(index);
}

void ScanIntegrator::resetEndpoints(std::size_t n) {
  // At most a quarter full, and stamped per scan so that emptying costs nothing.
  std::size_t cap = 1024;
  while (cap < 4 * n) cap *= 2;
  if (cap > end_keys_.size()) {
    end_keys_.assign(cap, 0);
    end_stamp_.assign(cap, 0);
    end_occupied_.assign(cap, 0);
  }
}

std::size_t ScanIntegrator::endpointSlot(std::uint64_t packed, bool& inserted) {
  const std::size_t mask = end_keys_.size() - 1;
  std::size_t s = slotOf(packed, mask);
  while (end_stamp_[s] == generation_ && end_keys_[s] != packed) s = (s + 1) & mask;
  inserted = end_stamp_[s] != generation_;
  if (inserted) {
    end_stamp_[s] = generation_;
    end_keys_[s] = packed;
    end_occupied_[s] = 0;
  }
  return s;
}

bool ScanIntegrator::isOccupiedEndpoint(std::uint64_t packed) const {
  const std::size_t mask = end_keys_.size() - 1;
  for (std::size_t s = slotOf(packed, mask); end_stamp_[s] == generation_; s = (s + 1) & mask) {
    if (end_keys_[s] == packed) return end_occupied_[s] != 0;
  }
  return false;
}

void ScanIntegrator::queueMiss(unsigned x, unsigned y, unsigned z) {
  const octomap::OcTreeKey k(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y),
                             static_cast<octomap::key_type>(z));
  Block& b = block(k);
  const unsigned w = z & 7;
  const std::uint64_t bit = bitOf(x, y);
  // A miss on a clamped-free voxel is a no-op in OctoMap; it needs neither queue nor update.
  if ((b.free[w] & bit) != 0) return;
  if (b.stamp != generation_) {
    std::fill(std::begin(b.ray), std::end(b.ray), 0);
    b.stamp = generation_;
  }
  if ((b.ray[w] & bit) != 0) return;
  b.ray[w] |= bit;
  misses_.push_back(k);
}

const octomap::OcTreeNode* ScanIntegrator::update(octomap::OcTree& tree,
                                                  const octomap::OcTreeKey& key, bool hit,
                                                  bool keep_occupied, bool& changed) {
  // OctoMap's updateNode(key, hit, lazy_eval=true) searches the key from the root and then
  // descends again to update it. When the key's leaf exists at full depth, that is one descent
  // and updateNodeLogOdds' arithmetic, repeated here; anything else (a missing or pruned node,
  // change detection) goes to updateNode.
  changed = true;
  const bool keep = keep_occupied && !hit;
  octomap::OcTreeNode* node = tree.getRoot();
  if (node == nullptr || tree.isChangeDetectionEnabled()) {
    octomap::OcTreeNode* found = keep && node != nullptr ? tree.search(key) : nullptr;
    if (found != nullptr && tree.isNodeOccupied(found)) {
      changed = false;
      return found;
    }
    return tree.updateNode(key, hit, true);
  }
  const unsigned depth = tree.getTreeDepth();
  for (unsigned d = 0; d < depth; ++d) {
    const unsigned pos = octomap::computeChildIdx(key, static_cast<int>(depth - 1 - d));
    if (!tree.nodeChildExists(node, pos)) {
      // A node without children here is a pruned leaf covering the key: the voxel was known,
      // with that leaf's state. Otherwise the key was never observed.
      const bool known = !tree.nodeHasChildren(node);
      const bool was_occupied = known && tree.isNodeOccupied(node);
      if (keep && was_occupied) {
        changed = false;
        return node;
      }
      const octomap::OcTreeNode* out = tree.updateNode(key, hit, true);
      changed = !known || out == nullptr || tree.isNodeOccupied(out) != was_occupied;
      return out;
    }
    node = tree.getNodeChild(node, pos);
  }
  const bool was_occupied = tree.isNodeOccupied(node);
  if (keep && was_occupied) {
    changed = false;
    return node;
  }
  const float u = hit ? tree.getProbHitLog() : tree.getProbMissLog();
  const float lo = tree.getClampingThresMinLog(), hi = tree.getClampingThresMaxLog();
  if ((u >= 0 && node->getLogOdds() >= hi) || (u <= 0 && node->getLogOdds() <= lo)) {
    changed = false;
    return node;
  }
  node->addValue(u);
  if (node->getLogOdds() < lo) {
    node->setLogOdds(lo);
  } else if (node->getLogOdds() > hi) {
    node->setLogOdds(hi);
  }
  changed = tree.isNodeOccupied(node) != was_occupied;
  return node;
}

void ScanIntegrator::insert(octomap::OcTree& tree, const std::vector<Vec3>& points_world,
                            const Vec3& frame_origin, const octomap::point3d& origin,
                            double max_range, InnerUpdater& written, ChangeTiles& changes,
                            std::uint64_t stamp, bool keep_occupied) {
  beginWrites(tree);
  // A stamp of zero marks never-used slots and blocks, so the generation skips it on wrapping.
  if (++generation_ == 0) {
    std::fill(end_stamp_.begin(), end_stamp_.end(), 0);
    for (Block& b : blocks_) b.stamp = 0;
    generation_ = 1;
  }

  // computeDiscreteUpdate: one ray to the centre of each distinct endpoint voxel.
  resetEndpoints(points_world.size());
  centres_.clear();
  for (const Vec3& w : points_world) {
    const Vec3 p = w - frame_origin;
    const octomap::point3d pf(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(p.z()));
    const octomap::OcTreeKey k = tree.coordToKey(pf);
    bool inserted = false;
    endpointSlot(packKey(k), inserted);
    if (inserted) centres_.push_back(tree.keyToCoord(k));
  }

  // computeUpdate without a bounding box: the same float expressions as OctoMap, so that the
  // range test and the shortened ray ends agree to the bit.
  misses_.clear();
  hits_.clear();
  // Most ray keys are clamped-free voxels of the block of the previous key: that test is kept
  // inline, so that the ray walk stays in registers; everything else is queueMiss' work.
  const auto miss = [this](unsigned x, unsigned y, unsigned z) {
    if (blockKey(x, y, z) == memo_key_ && (blocks_[memo_index_].free[z & 7] & bitOf(x, y)) != 0) {
      return;
    }
    queueMiss(x, y, z);
  };
  for (const octomap::point3d& p : centres_) {
    if (max_range < 0.0 || (p - origin).norm() <= max_range) {
      forEachRayKey(tree, origin, p, ray_, miss);
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) {
        bool inserted = false;
        const std::size_t s = endpointSlot(packKey(key), inserted);
        if (end_occupied_[s] == 0) {
          end_occupied_[s] = 1;
          hits_.push_back(key);
        }
      }
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d new_end = origin + direction * static_cast<float>(max_range);
      forEachRayKey(tree, origin, new_end, ray_, miss);
    }
  }

  // OctoMap applies the misses first and then the hits, to disjoint key sets and with lazy
  // evaluation: each update then only writes its own key's leaf (a pruned ancestor is expanded
  // into copies of itself), so the order within each set does not change the resulting tree.
  const float clamp_min = tree.getClampingThresMinLog();
  const float clamp_max = tree.getClampingThresMaxLog();
  for (const octomap::OcTreeKey& k : misses_) {
    if (isOccupiedEndpoint(packKey(k))) continue;  // OctoMap prefers hits over misses
    written.note(k);
    bool changed = false;
    const octomap::OcTreeNode* node = update(tree, k, /*hit=*/false, keep_occupied, changed);
    if (changed) changes.mark(k[0], k[0], k[1], k[1], stamp);
    Block& b = block(k);
    // A kept voxel may still be clamped occupied; any other miss leaves it below the clamp.
    if (node == nullptr || node->getLogOdds() < clamp_max) b.occ[wordOf(k)] &= ~bitOf(k);
    if (node != nullptr && node->getLogOdds() <= clamp_min) b.free[wordOf(k)] |= bitOf(k);
  }
  for (const octomap::OcTreeKey& k : hits_) {
    Block& b = block(k);
    // A hit on a clamped-occupied voxel is a no-op in OctoMap (updateNode's early abort).
    if ((b.occ[wordOf(k)] & bitOf(k)) != 0) continue;
    written.note(k);
    bool changed = false;
    const octomap::OcTreeNode* node = update(tree, k, /*hit=*/true, keep_occupied, changed);
    if (changed) changes.mark(k[0], k[0], k[1], k[1], stamp);
    b.free[wordOf(k)] &= ~bitOf(k);
    if (node != nullptr && node->getLogOdds() >= clamp_max) b.occ[wordOf(k)] |= bitOf(k);
  }
  noteWritesDone(tree);
  written.noteWritesDone(tree);
}

void ScanIntegrator::noteSet(const octomap::OcTreeKey& key, CellState state) {
  if (state == CellState::kUnknown) {
    Block* b = findBlock(key);
    if (b == nullptr) return;
    b->free[wordOf(key)] &= ~bitOf(key);
    b->occ[wordOf(key)] &= ~bitOf(key);
    return;
  }
  // setNodeValue stores exactly the clamping value, where OctoMap's updates early-abort.
  Block& b = block(key);
  if (state == CellState::kFree) {
    b.free[wordOf(key)] |= bitOf(key);
    b.occ[wordOf(key)] &= ~bitOf(key);
  } else {
    b.occ[wordOf(key)] |= bitOf(key);
    b.free[wordOf(key)] &= ~bitOf(key);
  }
}

}  // namespace gg::map::detail
