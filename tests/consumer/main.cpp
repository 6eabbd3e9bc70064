// Proves that an installed graphgain works for an OMPL user: graphgain's map classifier and its
// ExplorationRRG planner inside OMPL's SimpleSetup, exactly as in docs/architecture.md's example.
#include <cstdio>
#include <memory>
#include <vector>

#include <gg/map/occupancy_map.h>
#include <gg/map/state_classifier.h>
#include <gg/planners/classifying_motion_validator.h>
#include <gg/planners/exploration_rrg.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

int main() {
  // A fully observed 6 m x 6 m floor (normally the LiDAR builds this map).
  gg::map::OccupancyMap map{gg::map::MapConfig()};
  std::vector<gg::Vec3> floor, air;
  for (double x = -2.85; x < 3.0; x += 0.3) {
    for (double y = -2.85; y < 3.0; y += 0.3) {
      floor.emplace_back(x, y, -0.15);
      for (double z = 0.15; z < 1.5; z += 0.3) air.emplace_back(x, y, z);
    }
  }
  map.setCells(floor, gg::CellState::kOccupied);
  map.setCells(air, gg::CellState::kFree);
  auto classifier = std::make_shared<gg::map::StateClassifier>(map, gg::map::RobotConfig());

  // docs/architecture.md's embedding example starts here.
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-2.0, 2.0);
  ompl::geometric::SimpleSetup ss(space);
  gg::planners::installClassifier(ss.getSpaceInformation(), classifier);
  ss.setPlannerAllocator(gg::planners::allocExplorationRRG);
  ompl::base::ScopedState<> start(space), goal(space);
  start = std::vector<double>{-1.5, -1.5};
  goal = std::vector<double>{1.5, 1.5};
  ss.setStartAndGoalStates(start, goal, 0.3);
  const ompl::base::PlannerStatus status = ss.solve(1.0);
  // The example ends here.

  std::printf("consumer: %s with %s, %zu path states\n", status.asString().c_str(),
              ss.getPlanner()->getName().c_str(),
              status ? ss.getSolutionPath().getStateCount() : 0u);
  return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
