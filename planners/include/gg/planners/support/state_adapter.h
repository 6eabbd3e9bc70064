#ifndef GG_PLANNERS_SUPPORT_STATE_ADAPTER_H_
#define GG_PLANNERS_SUPPORT_STATE_ADAPTER_H_

#include <ompl/base/StateSpace.h>

#include "gg/common/types.h"

namespace gg::planners {

/// Reads and writes the planar position of OMPL states for the state spaces the exploration
/// planner understands: RealVectorStateSpace of dimension 2 (x, y) or 3 (x, y, z = sensor
/// height) and SE2StateSpace (x, y, yaw). Other spaces are "opaque": no planar position, so the
/// planner runs without a window as a plain RRG.
class StateAdapter {
 public:
  enum class Kind { kR2, kR3, kSE2, kOpaque };

  explicit StateAdapter(const ompl::base::StateSpace& space);

  Kind kind() const { return kind_; }
  bool planar() const { return kind_ != Kind::kOpaque; }

  /// Position of a state: (x, y, z) for R3, (x, y, 0) for R2 and SE2, zero for opaque spaces.
  Vec3 position(const ompl::base::State* state) const;
  /// Heading for SE2, 0 otherwise.
  double yaw(const ompl::base::State* state) const;
  /// Sets the heading of SE2 states; no effect on other spaces.
  void setYaw(ompl::base::State* state, double yaw) const;
  /// Sets x and y (and z for R3); no effect on opaque spaces.
  void setPosition(ompl::base::State* state, const Vec3& p) const;

 private:
  Kind kind_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_SUPPORT_STATE_ADAPTER_H_
