#ifndef GG_MAP_INNER_UPDATER_H_
#define GG_MAP_INNER_UPDATER_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

namespace gg::map::detail {

/// Refreshes an octree's inner nodes after lazy writes with exactly the result of OctoMap's
/// `updateInnerOccupancy()`, but only along the paths of the keys written since the last refresh.
///
/// `updateInnerOccupancy()` visits every node of the tree; an exploration map has millions, and
/// the pass before each plan and each look-ahead check was the loop's largest cost. An inner
/// node's value is the maximum of its children's, so it can only be stale when a leaf below it
/// was written: refreshing the ancestors of the written keys, deepest first, gives the same
/// values as the whole-tree pass provided the other inner nodes were correct, which holds while
/// every lazy write is reported (note()) and the tree is refreshed only through this class.
/// Anything else (noteAll(), or a node count that differs from the one after the last reported
/// write, e.g. an unreported lazy write that created nodes) falls back to the whole-tree pass.
///
/// The written keys are sorted by their child-index path (a Morton code), so that each subtree's
/// keys are contiguous and every inner node on the paths is refreshed exactly once. Not thread
/// safe.
class InnerUpdater {
 public:
  /// Records a key whose leaf a lazy write changed, created or deleted. Past kMaxKeys recorded
  /// keys the next refresh is a whole-tree pass, which bounds the memory when none is asked for.
  void note(const octomap::OcTreeKey& key) {
    if (full_) return;
    if (keys_.size() >= kMaxKeys) {
      noteAll();
      return;
    }
    keys_.push_back(key);
  }
  /// Records writes that were not reported key by key: the next apply() refreshes everything.
  void noteAll() {
    full_ = true;
    keys_.clear();
  }
  /// Records the tree's node count after reported writes (the guard of the class comment).
  void noteWritesDone(const octomap::OcTree& tree) { size_after_writes_ = tree.size(); }
  /// True when a refresh is pending.
  bool pending() const { return full_ || !keys_.empty(); }
  /// Refreshes the inner nodes and forgets the recorded writes.
  void apply(octomap::OcTree& tree);

 private:
  static constexpr std::size_t kMaxKeys = std::size_t{1} << 22;

  void refresh(octomap::OcTree& tree, octomap::OcTreeNode* node, unsigned depth, std::size_t lo,
               std::size_t hi);

  std::vector<octomap::OcTreeKey> keys_;
  std::vector<std::uint64_t> codes_;  // scratch of apply(), reused
  bool full_ = false;
  std::size_t size_after_writes_ = 0;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_INNER_UPDATER_H_
