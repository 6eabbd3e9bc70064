#ifndef GG_EXPLORE_ROBOT_DRIVER_H_
#define GG_EXPLORE_ROBOT_DRIVER_H_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gg/common/types.h"
#include "gg/explore/explore_config.h"
#include "gg/world/body_check.h"
#include "gg/world/ground_truth.h"

namespace gg::explore {

/// The simulated robot's pose: where it stands (x, y, heading) and its ground height.
struct RobotPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double ground_z = 0.0;  ///< The ground truth's floor surface under the robot.
};

/// What one control step did.
enum class StepResult {
  kMoved,    ///< The robot turned and/or advanced.
  kReached,  ///< The robot is at the last waypoint.
  kBlocked,  ///< The next position is not standable in the ground truth: a collision.
};

/// Drives the simulated ground robot along a polyline of waypoints with a speed limit and a
/// turn-rate limit: it turns in place while the heading error exceeds turn_in_place_deg, and
/// otherwise drives at top speed (scaled by the cosine of the error) while steering toward the
/// waypoint. With the default turn_in_place_deg = 0 it turns onto each edge exactly and drives
/// it straight, landing on every waypoint: the polyline the planner checked, not an arc near it.
///
/// Every step is checked against the ground truth with the robot's body at its exact new
/// position (world::BodyCheck: the footprint on ground within the step and slope limits of the
/// current ground, no drop, no solid ground-truth cell overlapping the body). A step that fails
/// is not taken and is reported as kBlocked (the loop counts it as a collision).
class RobotDriver {
 public:
  /// Keeps a reference to the ground truth, which must outlive it.
  RobotDriver(const world::GroundTruth& truth, const map::RobotConfig& robot,
              const LoopConfig& loop);

  /// Replaces the waypoints (sensor positions; the robot steers by their x and y).
  void setPath(const std::vector<Vec3>& waypoints);
  /// The waypoints still ahead, the current one first, until `distance` (x/y) of path from
  /// (x, y) is covered: what the robot checks against its map as it drives.
  std::vector<Vec3> lookahead(double x, double y, double distance) const;
  /// The waypoint the current edge starts from (the one before the current waypoint), if any.
  std::optional<Vec3> edgeStart() const {
    if (next_ == 0 || next_ > path_.size()) return std::nullopt;
    return path_[next_ - 1];
  }
  void clearPath() {
    path_.clear();
    next_ = 0;
  }
  bool hasPath() const { return next_ < path_.size(); }
  /// Index of the current waypoint in the path given to setPath().
  std::size_t nextIndex() const { return next_; }
  /// Waypoints left, the current one included.
  std::size_t remainingWaypoints() const { return path_.size() - next_; }

  /// One control step of `dt` seconds from `pose` (updated in place). `distance` grows by the
  /// distance driven.
  StepResult step(RobotPose& pose, double dt, double* distance);
  /// Where the last kBlocked step would have taken the robot, and the ground truth's refusal
  /// (its rule and the reason in words).
  const Vec2& refusedAt() const { return refused_at_; }
  const world::Refusal& refusal() const { return refusal_; }
  /// Turns in place by at most the turn-rate limit toward `target_yaw` (start-up turn).
  void turn(RobotPose& pose, double dt, double target_yaw) const;

  /// The ground-truth ground of the robot standing exactly at (x, y), its ground searched near
  /// `ref_ground` (world::BodyCheck), or NaN when it cannot stand there.
  double standableGround(double x, double y, double ref_ground) const {
    return body_.groundAt(x, y, ref_ground);
  }

 private:
  LoopConfig loop_;
  world::BodyCheck body_;
  Vec2 refused_at_ = Vec2::Zero();
  world::Refusal refusal_;
  std::vector<Vec3> path_;
  std::size_t next_ = 0;
};

/// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

/// The way back after a refused step: the robot's earlier positions `visited` (oldest first,
/// ending where it stands, `here`), newest first and without repeats, until the way back is at
/// least `length` long (or the positions run out). Each was reached by an allowed step, so the
/// robot can reverse through them one by one. Empty when `length` is 0.
std::vector<Vec2> wayBack(const std::vector<Vec2>& visited, const Vec2& here, double length);

}  // namespace gg::explore

#endif  // GG_EXPLORE_ROBOT_DRIVER_H_
