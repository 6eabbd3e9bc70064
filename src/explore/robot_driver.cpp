#include "gg/explore/robot_driver.h"

#include <algorithm>
#include <cmath>

namespace gg::explore {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
}  // namespace

double wrapAngle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

RobotDriver::RobotDriver(const world::GroundTruth& truth, const map::RobotConfig& robot,
                         const LoopConfig& loop)
    : loop_(loop), body_(truth.grid(), robot, truth.unknownCells()) {}

void RobotDriver::setPath(const std::vector<Vec3>& waypoints) {
  path_ = waypoints;
  next_ = 0;
}

std::vector<Vec3> RobotDriver::lookahead(double x, double y, double distance) const {
  std::vector<Vec3> out;
  Vec2 at(x, y);
  double covered = 0.0;
  for (std::size_t i = next_; i < path_.size() && covered < distance; ++i) {
    covered += (path_[i].head<2>() - at).norm();
    at = path_[i].head<2>();
    out.push_back(path_[i]);
  }
  return out;
}

void RobotDriver::turn(RobotPose& pose, double dt, double target_yaw) const {
  const double max_turn = loop_.max_yaw_rate_dps * kDegToRad * dt;
  const double error = wrapAngle(target_yaw - pose.yaw);
  pose.yaw = wrapAngle(pose.yaw + std::clamp(error, -max_turn, max_turn));
}

StepResult RobotDriver::step(RobotPose& pose, double dt, double* distance) {
  // Waypoints the robot already stands on are skipped. The path starts at the robot, so the
  // first may be skipped within the tolerance; later ones only once the robot stands exactly on
  // them (every approach ends on the waypoint itself), since skipping one early cuts the corner
  // the planner went round (default world: door jambs grazed by a few centimetres).
  const Vec2 here(pose.x, pose.y);
  while (next_ < path_.size() && (path_[next_].head<2>() - here).norm() <=
                                     (next_ == 0 ? loop_.waypoint_tolerance_m : 1e-9)) {
    ++next_;
  }
  if (next_ >= path_.size()) return StepResult::kReached;
  const Vec2 target = path_[next_].head<2>();
  const Vec2 to = target - here;
  const double heading = std::atan2(to.y(), to.x());
  const double max_turn = loop_.max_yaw_rate_dps * kDegToRad * dt;
  const double error = wrapAngle(heading - pose.yaw);
  // Within one step's turn the heading snaps onto the waypoint's bearing, so with
  // turn_in_place_deg = 0 the robot drives exactly along the straight edges the planner checked.
  const double yaw = std::abs(error) <= max_turn
                         ? heading
                         : wrapAngle(pose.yaw + std::clamp(error, -max_turn, max_turn));
  const double remaining_error = wrapAngle(heading - yaw);
  double advance = 0.0;
  if (std::abs(remaining_error) <= loop_.turn_in_place_deg * kDegToRad) {
    advance = std::min(to.norm(), loop_.max_speed_mps * dt * std::cos(remaining_error));
  }
  if (advance <= 0.0) {
    pose.yaw = yaw;
    return StepResult::kMoved;
  }
  // Move along the new heading; the last bit lands on the waypoint itself.
  Vec2 next = here + advance * Vec2(std::cos(yaw), std::sin(yaw));
  if (advance >= to.norm() - 1e-9) next = target;
  const double ground = body_.groundAt(next.x(), next.y(), pose.ground_z, &refusal_);
  if (!std::isfinite(ground)) {
    refused_at_ = next;
    pose.yaw = yaw;
    return StepResult::kBlocked;
  }
  *distance += (next - here).norm();
  pose.x = next.x();
  pose.y = next.y();
  pose.yaw = yaw;
  pose.ground_z = ground;
  return StepResult::kMoved;
}

std::vector<Vec2> wayBack(const std::vector<Vec2>& visited, const Vec2& here, double length) {
  std::vector<Vec2> back;
  double covered = 0.0;
  Vec2 at = here;
  for (std::size_t i = visited.size(); i-- > 0 && covered < length;) {
    const double d = (visited[i] - at).norm();
    if (d < 1e-9) continue;  // turning in place, or the position it stands at
    back.push_back(visited[i]);
    covered += d;
    at = visited[i];
  }
  return back;
}

}  // namespace gg::explore
