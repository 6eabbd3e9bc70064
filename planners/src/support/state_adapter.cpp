#include "gg/planners/support/state_adapter.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

namespace gg::planners {

namespace ob = ompl::base;

StateAdapter::StateAdapter(const ob::StateSpace& space) : kind_(Kind::kOpaque) {
  if (space.getType() == ob::STATE_SPACE_SE2) {
    kind_ = Kind::kSE2;
  } else if (space.getType() == ob::STATE_SPACE_REAL_VECTOR && space.getDimension() == 2) {
    kind_ = Kind::kR2;
  } else if (space.getType() == ob::STATE_SPACE_REAL_VECTOR && space.getDimension() == 3) {
    kind_ = Kind::kR3;
  }
}

Vec3 StateAdapter::position(const ob::State* state) const {
  switch (kind_) {
    case Kind::kSE2: {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      return Vec3(s->getX(), s->getY(), 0.0);
    }
    case Kind::kR2: {
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      return Vec3(v[0], v[1], 0.0);
    }
    case Kind::kR3: {
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      return Vec3(v[0], v[1], v[2]);
    }
    case Kind::kOpaque:
      break;
  }
  return Vec3::Zero();
}

double StateAdapter::yaw(const ob::State* state) const {
  return kind_ == Kind::kSE2 ? state->as<ob::SE2StateSpace::StateType>()->getYaw() : 0.0;
}

void StateAdapter::setYaw(ob::State* state, double yaw) const {
  if (kind_ == Kind::kSE2) state->as<ob::SE2StateSpace::StateType>()->setYaw(yaw);
}

void StateAdapter::setPosition(ob::State* state, const Vec3& p) const {
  switch (kind_) {
    case Kind::kSE2: {
      auto* s = state->as<ob::SE2StateSpace::StateType>();
      s->setX(p.x());
      s->setY(p.y());
      return;
    }
    case Kind::kR2:
    case Kind::kR3: {
      double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = p.x();
      v[1] = p.y();
      if (kind_ == Kind::kR3) v[2] = p.z();
      return;
    }
    case Kind::kOpaque:
      return;
  }
}

}  // namespace gg::planners
