#ifndef GG_EXPLORE_RELOCATION_ATTEMPTS_H_
#define GG_EXPLORE_RELOCATION_ATTEMPTS_H_

#include <map>
#include <utility>

#include "gg/common/types.h"

namespace gg::explore {

/// How a drive along a path ended (the exploration loop's drive()).
enum class DriveEnd {
  kReached,   ///< The path's end was reached.
  kPeriod,    ///< The time allowed ran out with path left (local drives only).
  kObstacle,  ///< The robot's map showed the path ahead blocked; the robot stopped short.
  kBlocked,   ///< The ground truth refused a step (a collision); the robot backed off.
  kStopped,   ///< Interrupted, or the simulated-time cap was met.
};

/// What the global stage does after a relocation drive (RelocationAttempts::afterDrive()).
struct AfterRelocation {
  /// Remove the edge of the step the ground truth refused (the path's edge being driven).
  bool remove_refused_edge = false;
  /// Remove the path's edges ahead that the robot's map now shows blocked.
  bool drop_blocked_edges = false;
  /// Give up the target node's relocation candidates.
  bool give_up_candidate = false;
  /// Give up the target frontier (only for a frontier target).
  bool give_up_frontier = false;
};

/// The global stage's memory of its relocation attempts, and the verdict on each drive's end.
///
/// Attempts are counted per target by the whole-metre cell (rounded x, y) of its goal: the
/// frontier for a frontier relocation (a cluster's representative frontier may move between
/// attempts), else the target node.
/// - kObstacle: the blocked edges go, and at the second such stop short of a target it is given
///   up (candidate and frontier).
/// - kReached at a frontier target: at the second arrival the frontier is given up (the LiDAR
///   cannot see it from where the graph reaches); a candidate target is not counted.
/// - kBlocked: the refused edge and the blocked edges go, and the target is given up at once.
/// - kPeriod, kStopped: nothing.
/// Only kObstacle and kReached at a frontier count an attempt.
class RelocationAttempts {
 public:
  /// The verdict on a relocation drive to `goal` (x/y) that ended as `end`; `frontier` says
  /// whether the target was a frontier.
  AfterRelocation afterDrive(DriveEnd end, const Vec2& goal, bool frontier);
  /// The attempts counted so far at the metre cell of `goal`.
  int attempts(const Vec2& goal) const;

 private:
  static std::pair<long long, long long> cell(const Vec2& goal);

  std::map<std::pair<long long, long long>, int> attempts_;
};

}  // namespace gg::explore

#endif  // GG_EXPLORE_RELOCATION_ATTEMPTS_H_
