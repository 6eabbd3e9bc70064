#include "gg/explore/relocation_attempts.h"

#include <cmath>

namespace gg::explore {

std::pair<long long, long long> RelocationAttempts::cell(const Vec2& goal) {
  return {std::llround(goal.x()), std::llround(goal.y())};
}

int RelocationAttempts::attempts(const Vec2& goal) const {
  const auto it = attempts_.find(cell(goal));
  return it == attempts_.end() ? 0 : it->second;
}

AfterRelocation RelocationAttempts::afterDrive(DriveEnd end, const Vec2& goal, bool frontier) {
  AfterRelocation out;
  const auto attempt = [&] { return ++attempts_[cell(goal)]; };
  if (end == DriveEnd::kObstacle) {
    out.drop_blocked_edges = true;
    // A target the robot was stopped short of twice is given up: the map keeps showing the
    // graph's ways to it blocked (default world, seed 2: one frontier chosen three times in
    // 120 s, never reached, until the run stalled).
    if (attempt() >= 2) {
      out.give_up_candidate = true;
      out.give_up_frontier = frontier;
    }
  }
  // At the node of a frontier the robot has looked at it while arriving. A frontier still
  // there at the second arrival is given up: the LiDAR cannot see it from where the graph
  // reaches. Without this the watchdog sent the robot back to one frontier node every 40 s for
  // 300 s (default world, seed 3); giving up at the first arrival left a room behind a door
  // that the 0.3 m voxels narrow to 0.9 m unexplored (seed 1, room N6).
  if (end == DriveEnd::kReached && frontier && attempt() >= 2) out.give_up_frontier = true;
  if (end == DriveEnd::kBlocked) {
    // The ground truth refused a step on the edge being driven: that edge goes whatever the
    // map says of it (the map may not explain the refusal), the others the map now shows
    // blocked go too, and the target is given up, so that the same refusal cannot repeat at
    // every iteration (default world, seed 2, at the pit's edge: over 500 refusals in a row).
    out.remove_refused_edge = true;
    out.drop_blocked_edges = true;
    out.give_up_candidate = true;
    out.give_up_frontier = frontier;
  }
  return out;
}

}  // namespace gg::explore
