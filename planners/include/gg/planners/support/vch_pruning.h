#ifndef GG_PLANNERS_SUPPORT_VCH_PRUNING_H_
#define GG_PLANNERS_SUPPORT_VCH_PRUNING_H_

#include <vector>

#include "gg/common/exploration_tree.h"
#include "gg/common/types.h"

namespace gg::planners {

/// One point of the hull input V_ch (gg::VchPoint, common to the planner and the saved problems).
using gg::VchPoint;

/// The sliding window a carried V_ch is pruned against: the axis-aligned box
/// |x - centre.x| <= half_x, |y - centre.y| <= half_y, and the pruned range, that box grown by
/// `margin` on every side.
struct VchWindow {
  Vec2 centre = Vec2::Zero();
  double half_x = 15.0;
  double half_y = 15.0;
  double margin = 2.0;
};

/// The paper's §III pruning of V_ch when the sliding window moves: "the pruned range is slightly
/// larger than the updated sliding window range; nodes outside the updated sliding window are
/// marked beyond-sliding-window, successful and occupied nodes within the window are left
/// unchanged, and unknown nodes are ignored". Precisely, for each point:
/// - outside the pruned range: dropped;
/// - inside the pruned range but outside the window: kept, relabelled beyond-window (so the hull
///   does not credit gain across the part of V_ch the new window no longer re-examines);
/// - inside the window: successful and occupied points are kept unchanged; unknown points are
///   dropped (the new graph re-tests those frontiers), and so are beyond-window points (the
///   window now covers them, so the new graph decides what lies there).
/// The order of the kept points is the input order. A point on the window's edge is inside.
std::vector<VchPoint> pruneCarriedVch(const std::vector<VchPoint>& points, const VchWindow& window);

}  // namespace gg::planners

#endif  // GG_PLANNERS_SUPPORT_VCH_PRUNING_H_
