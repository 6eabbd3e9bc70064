#include "gg/planners/map_validity_checker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

namespace gg::planners {

namespace ob = ompl::base;

MapValidityChecker::MapValidityChecker(const ob::SpaceInformationPtr& si,
                                       std::shared_ptr<const map::StateClassifier> classifier,
                                       double ground_z)
    : ob::StateValidityChecker(si), classifier_(std::move(classifier)), ground_z_(ground_z) {
  if (!classifier_) throw ompl::Exception("MapValidityChecker: the classifier is null");
  const ob::StateSpacePtr& space = si->getStateSpace();
  if (space->getType() == ob::STATE_SPACE_SE2) {
    kind_ = Kind::kSE2;
  } else if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2) {
    kind_ = Kind::kR2;
  } else if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 3) {
    kind_ = Kind::kR3;
  } else {
    throw ompl::Exception("MapValidityChecker: unsupported state space " + space->getName() +
                          " (use RealVectorStateSpace(2|3) or SE2StateSpace)");
  }
}

map::StateResult MapValidityChecker::classify(const ob::State* state) const {
  switch (kind_) {
    case Kind::kSE2: {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      return classifier_->classifyAt(s->getX(), s->getY(), ground_z_, s->getYaw());
    }
    case Kind::kR2: {
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      return classifier_->classifyAt(v[0], v[1], ground_z_);
    }
    case Kind::kR3:
      break;
  }
  const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return classifier_->classify(Vec3(v[0], v[1], v[2]));
}

bool MapValidityChecker::isValid(const ob::State* state) const {
  return classify(state).state == map::StateClass::kFree;
}

}  // namespace gg::planners
