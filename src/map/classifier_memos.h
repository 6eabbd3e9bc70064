#ifndef GG_MAP_CLASSIFIER_MEMOS_H_
#define GG_MAP_CLASSIFIER_MEMOS_H_

#include "cell_memo.h"

#include "gg/map/occupancy_map.h"

namespace gg::map::detail {

// The voxel memos StateClassifier's queries on this thread read through, shared by its state
// and motion checks (two translation units, hence inline variables: one per thread each).
// The memo of the motion check running on this thread, or null outside one.
inline thread_local CellMemo* active_memo = nullptr;
// The memo of a MemoScope alive on this thread and the map it is for (null: none).
inline thread_local CellMemo* scope_memo = nullptr;
inline thread_local const OccupancyMap* scope_map = nullptr;

// Sets this thread's active memo for the lifetime of the object.
struct ActiveMemo {
  explicit ActiveMemo(CellMemo* m) : previous(active_memo) { active_memo = m; }
  ~ActiveMemo() { active_memo = previous; }
  ActiveMemo(const ActiveMemo&) = delete;
  ActiveMemo& operator=(const ActiveMemo&) = delete;
  CellMemo* previous;
};

}  // namespace gg::map::detail

#endif  // GG_MAP_CLASSIFIER_MEMOS_H_
