#include "inner_updater.h"

#include <algorithm>

namespace gg::map::detail {

namespace {

// The child-index path of a key as a number: the index of the child taken at tree depth d
// (OctoMap's computeChildIdx(key, tree_depth - 1 - d)) in bits 3 * (tree_depth - 1 - d) and up,
// so that sorting groups every subtree's keys and orders them by child index at each level.
std::uint64_t pathCode(const octomap::OcTreeKey& k, unsigned tree_depth) {
  std::uint64_t code = 0;
  for (unsigned l = 0; l < tree_depth; ++l) {
    const std::uint64_t idx =
        ((k[0] >> l) & 1U) | (((k[1] >> l) & 1U) << 1) | (((k[2] >> l) & 1U) << 2);
    code |= idx << (3 * l);
  }
  return code;
}

}  // namespace

void InnerUpdater::apply(octomap::OcTree& tree) {
  octomap::OcTreeNode* root = tree.getRoot();
  if (full_ || tree.size() != size_after_writes_) {
    tree.updateInnerOccupancy();
  } else if (root != nullptr && !keys_.empty() && tree.nodeHasChildren(root)) {
    const unsigned depth = tree.getTreeDepth();
    codes_.clear();
    codes_.reserve(keys_.size());
    for (const octomap::OcTreeKey& k : keys_) codes_.push_back(pathCode(k, depth));
    std::sort(codes_.begin(), codes_.end());
    codes_.erase(std::unique(codes_.begin(), codes_.end()), codes_.end());
    refresh(tree, root, 0, 0, codes_.size());
  }
  keys_.clear();
  full_ = false;
  size_after_writes_ = tree.size();
}

void InnerUpdater::refresh(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth,
                           std::size_t lo, std::size_t hi) {
  const unsigned tree_depth = tree.getTreeDepth();
  // Children at the last level are leaves: nothing below them to refresh.
  if (depth + 1 < tree_depth) {
    const unsigned shift = 3 * (tree_depth - 1 - depth);
    std::size_t i = lo;
    while (i < hi) {
      const unsigned child = static_cast<unsigned>((codes_[i] >> shift) & 7U);
      std::size_t j = i + 1;
      while (j < hi && static_cast<unsigned>((codes_[j] >> shift) & 7U) == child) ++j;
      // A written key whose path no longer exists was deleted, and deleteNode() refreshed its
      // ancestors itself; a child without children is a leaf (possibly pruned) and has no
      // inner value to refresh.
      if (tree.nodeChildExists(node, child)) {
        octomap::OcTreeNode* c = tree.getNodeChild(node, child);
        if (tree.nodeHasChildren(c)) refresh(tree, c, depth + 1, i, j);
      }
      i = j;
    }
  }
  node->updateOccupancyChildren();
}

}  // namespace gg::map::detail
