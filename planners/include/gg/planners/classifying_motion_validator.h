#ifndef GG_PLANNERS_CLASSIFYING_MOTION_VALIDATOR_H_
#define GG_PLANNERS_CLASSIFYING_MOTION_VALIDATOR_H_

#include <memory>

#include <ompl/base/MotionValidator.h>

#include "gg/map/state_classifier.h"
#include "gg/planners/map_validity_checker.h"

namespace gg::planners {

/// An ompl::base::MotionValidator that walks a motion with gg::map::StateClassifier (the robot
/// follows the terrain; samples every half map voxel) and can report why a motion failed.
///
/// The two standard overloads keep every OMPL planner working; classifyMotion() is the
/// failure-aware query the exploration planner finds with a dynamic_cast. All three update the
/// valid/invalid counters that Benchmark reports. Thread safety: the queries are const; the
/// counters are plain integers as in OMPL's DiscreteMotionValidator.
class ClassifyingMotionValidator : public ompl::base::MotionValidator {
 public:
  ClassifyingMotionValidator(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const MapValidityChecker> checker);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// Classifies the motion s1 -> s2: the first failing sample, its class and fraction.
  map::MotionResult classifyMotion(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /// Classifies the motion between two graph nodes: as classifyMotion, and, where the states
  /// hold their own height (an R^3 space), the robot must arrive on s2's ground
  /// (map::StateClassifier::classifyEdge), not on a deck above or below it.
  map::MotionResult classifyEdge(const ompl::base::State* s1, const ompl::base::State* s2) const;

  const MapValidityChecker& checker() const { return *checker_; }

 private:
  map::MotionResult counted(const map::MotionResult& r) const;
  std::shared_ptr<const MapValidityChecker> checker_;
};

/// Installs a MapValidityChecker and a ClassifyingMotionValidator on `si` (before si->setup()).
void installClassifier(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const map::StateClassifier> classifier,
                       double ground_z = 0.0);

}  // namespace gg::planners

#endif  // GG_PLANNERS_CLASSIFYING_MOTION_VALIDATOR_H_
