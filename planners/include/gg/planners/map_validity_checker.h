#ifndef GG_PLANNERS_MAP_VALIDITY_CHECKER_H_
#define GG_PLANNERS_MAP_VALIDITY_CHECKER_H_

#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "gg/common/types.h"
#include "gg/map/state_classifier.h"

namespace gg::planners {

/// An ompl::base::StateValidityChecker over gg::map::StateClassifier: a state is valid when it
/// is classified free. classify() exposes the full class to failure-aware planners.
///
/// Supported state spaces: RealVectorStateSpace of dimension 2 (x, y; the ground is searched
/// near `ground_z`), of dimension 3 (the sensor position x, y, z) and SE2StateSpace (x, y, yaw;
/// ground near `ground_z`). Thread safe as the classifier is.
class MapValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// @throws ompl::Exception when the state space is not one of the supported ones.
  MapValidityChecker(const ompl::base::SpaceInformationPtr& si,
                     std::shared_ptr<const map::StateClassifier> classifier, double ground_z = 0.0);

  bool isValid(const ompl::base::State* state) const override;

  /// Full classification of a state (free, occupied, unknown, outside window).
  map::StateResult classify(const ompl::base::State* state) const;

  const map::StateClassifier& classifier() const { return *classifier_; }

 private:
  enum class Kind { kR2, kR3, kSE2 };
  std::shared_ptr<const map::StateClassifier> classifier_;
  double ground_z_;
  Kind kind_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_MAP_VALIDITY_CHECKER_H_
