// Proves that an installed graphgain works for an OMPL user: a map, the classifier and OMPL's
// SimpleSetup with graphgain's validity checker.
#include <cstdio>
#include <memory>
#include <vector>

#include <gg/map/occupancy_map.h>
#include <gg/map/state_classifier.h>
#include <gg/planners/map_validity_checker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

int main() {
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

  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-2.0, 2.0);
  ompl::geometric::SimpleSetup ss(space);
  ss.setStateValidityChecker(
      std::make_shared<gg::planners::MapValidityChecker>(ss.getSpaceInformation(), classifier));
  ompl::base::ScopedState<> start(space), goal(space);
  start[0] = -1.5;
  start[1] = -1.5;
  goal[0] = 1.5;
  goal[1] = 1.5;
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss.getSpaceInformation()));
  const bool solved = static_cast<bool>(ss.solve(1.0));
  std::printf("consumer: solved=%d\n", solved ? 1 : 0);
  return solved ? 0 : 1;
}
