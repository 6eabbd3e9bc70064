#include "gg/planners/map_validity_checker.h"

#include <ompl/util/Exception.h>

namespace gg::planners {

namespace ob = ompl::base;

MapValidityChecker::MapValidityChecker(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const map::StateClassifier> classifier,
                                       double ground_z)
    : ob::StateValidityChecker(si),
      classifier_(std::move(classifier)),
      ground_z_(ground_z),
      adapter_(*si->getStateSpace()) {
  if (!classifier_) throw ompl::Exception("MapValidityChecker: the classifier is null");
  if (!adapter_.planar()) {
    throw ompl::Exception("MapValidityChecker: unsupported state space " +
                          si->getStateSpace()->getName() +
                          " (use RealVectorStateSpace(2|3) or SE2StateSpace)");
  }
}

Vec3 MapValidityChecker::sensorPosition(const ob::State* state) const {
  Vec3 p = adapter_.position(state);
  if (adapter_.kind() != StateAdapter::Kind::kR3) {
    p.z() = ground_z_ + classifier_->robot().sensor_height;
  }
  return p;
}

map::StateResult MapValidityChecker::classify(const ob::State* state) const {
  return classifier_->classify(sensorPosition(state), adapter_.yaw(state));
}

bool MapValidityChecker::isValid(const ob::State* state) const {
  return classify(state).state == map::StateClass::kFree;
}

}  // namespace gg::planners
