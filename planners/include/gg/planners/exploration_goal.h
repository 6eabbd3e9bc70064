#ifndef GG_PLANNERS_EXPLORATION_GOAL_H_
#define GG_PLANNERS_EXPLORATION_GOAL_H_

#include <limits>

#include <ompl/base/Goal.h>

namespace gg::planners {

/// The goal of an exploration query: there is no goal state, the ranker picks the target. It is
/// never satisfied (so goal-directed planners just explore until their time runs out) and exists
/// because OMPL requires a goal in every problem definition.
class ExplorationGoal : public ompl::base::Goal {
 public:
  explicit ExplorationGoal(const ompl::base::SpaceInformationPtr& si) : ompl::base::Goal(si) {}
  bool isSatisfied(const ompl::base::State* /*state*/) const override { return false; }
  bool isSatisfied(const ompl::base::State* /*state*/, double* distance) const override {
    if (distance != nullptr) *distance = std::numeric_limits<double>::infinity();
    return false;
  }
};

}  // namespace gg::planners

#endif  // GG_PLANNERS_EXPLORATION_GOAL_H_
