#ifndef GG_PLANNERS_MAP_VALIDITY_CHECKER_H_
#define GG_PLANNERS_MAP_VALIDITY_CHECKER_H_

#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "gg/common/types.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/support/state_adapter.h"

namespace gg::planners {

/// An ompl::base::StateValidityChecker over gg::map::StateClassifier: a state is valid when it
/// is classified free. classify() exposes the full class to failure-aware planners, which find it
/// with a dynamic_cast; other planners see an ordinary checker.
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

  /// The sensor position the classifier uses for a state: (x, y, z) for R3 states, and
  /// (x, y, ground_z + sensor height) for 2-D and SE2 states.
  Vec3 sensorPosition(const ompl::base::State* state) const;

  const map::StateClassifier& classifier() const { return *classifier_; }
  const StateAdapter& adapter() const { return adapter_; }

 private:
  std::shared_ptr<const map::StateClassifier> classifier_;
  double ground_z_;
  StateAdapter adapter_;
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_MAP_VALIDITY_CHECKER_H_
