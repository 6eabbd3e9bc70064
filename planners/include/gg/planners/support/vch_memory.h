#ifndef GG_PLANNERS_SUPPORT_VCH_MEMORY_H_
#define GG_PLANNERS_SUPPORT_VCH_MEMORY_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/planners/support/vch_pruning.h"

namespace gg::planners {

/// An exploration-wide store of V_ch points (LocalStageConfig::global_vch_memory): the official
/// Graph Gain code adds the global graph's vertices near the window to V_ch as successful
/// points, so that the hull also covers space explored in earlier windows. This store keeps the
/// successful and occupied points of every iteration, one per cell of a 3-D grid (the hull's
/// down-sampling cell by default), and hands those near the next window to the planner, whose
/// pruning rule (pruneCarriedVch) then treats them as any carried V_ch.
///
/// An occupied point is persistent: once a cell holds one, later successful points do not
/// replace it (a wall seen once stays a wall for the hull). Unknown and beyond-window points are
/// not stored: they describe one window's frontier, which the next graph re-tests.
class VchMemory {
 public:
  /// @param[in] cell the grid's cell edge (m), > 0.
  explicit VchMemory(double cell = 0.5);

  /// Stores the successful and occupied points of one iteration's V_ch.
  void record(const std::vector<VchPoint>& vch);
  /// Appends the stored points whose x/y lie in `window` grown by its margin (the pruned range),
  /// in the grid's order (deterministic).
  void appendNear(const VchWindow& window, std::vector<VchPoint>* out) const;
  std::size_t size() const { return cells_.size(); }

 private:
  using Key = std::tuple<std::int64_t, std::int64_t, std::int64_t>;
  Key keyOf(const Vec3& p) const;

  double cell_;
  std::map<Key, VchPoint> cells_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_SUPPORT_VCH_MEMORY_H_
