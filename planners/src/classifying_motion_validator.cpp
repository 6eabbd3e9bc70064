#include "gg/planners/classifying_motion_validator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace gg::planners {

namespace ob = ompl::base;

ClassifyingMotionValidator::ClassifyingMotionValidator(
    const ob::SpaceInformationPtr& si, std::shared_ptr<const MapValidityChecker> checker)
    : ob::MotionValidator(si), checker_(std::move(checker)) {
  if (!checker_) throw ompl::Exception("ClassifyingMotionValidator: the checker is null");
}

map::MotionResult ClassifyingMotionValidator::classifyMotion(const ob::State* s1,
                                                             const ob::State* s2) const {
  return counted(checker_->classifier().classifyMotion(
      checker_->sensorPosition(s1), checker_->sensorPosition(s2), checker_->adapter().yaw(s2)));
}

map::MotionResult ClassifyingMotionValidator::classifyEdge(const ob::State* s1,
                                                           const ob::State* s2) const {
  // A planar state's height is the problem's ground, not its own: only R^3 states say where
  // the robot stands.
  if (checker_->adapter().kind() != StateAdapter::Kind::kR3) return classifyMotion(s1, s2);
  return counted(checker_->classifier().classifyEdge(
      checker_->sensorPosition(s1), checker_->sensorPosition(s2), checker_->adapter().yaw(s2)));
}

map::MotionResult ClassifyingMotionValidator::counted(const map::MotionResult& r) const {
  // OMPL's own tallies of valid and invalid motions, which its benchmark reports.
  if (r.state == map::StateClass::kFree) {
    ++valid_;
  } else {
    ++invalid_;
  }
  return r;
}

bool ClassifyingMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  return classifyMotion(s1, s2).state == map::StateClass::kFree;
}

bool ClassifyingMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                             std::pair<ob::State*, double>& last_valid) const {
  const map::MotionResult r = classifyMotion(s1, s2);
  if (r.state == map::StateClass::kFree) return true;
  last_valid.second = r.last_valid_fraction;
  if (last_valid.first != nullptr) {
    si_->getStateSpace()->interpolate(s1, s2, r.last_valid_fraction, last_valid.first);
    checker_->adapter().setPosition(last_valid.first, r.last_valid);
  }
  return false;
}

void installClassifier(const ob::SpaceInformationPtr& si,
                       std::shared_ptr<const map::StateClassifier> classifier, double ground_z) {
  auto checker = std::make_shared<MapValidityChecker>(si, std::move(classifier), ground_z);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(std::make_shared<ClassifyingMotionValidator>(si, checker));
}

}  // namespace gg::planners
