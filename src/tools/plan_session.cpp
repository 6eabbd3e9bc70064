#include "plan_session.h"

#include <chrono>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "gg/common/error.h"
#include "gg/gain/exploration_ranker.h"
#include "gg/map/robot_footprint.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/sensor/simulated_lidar.h"

namespace gg::tools {

namespace ob = ompl::base;

PlanSession::PlanSession(const world::GroundTruth& truth, const PlanSessionOptions& options)
    : options_(options) {
  const map::RobotConfig& robot = options.robot;
  floor_ = world::analyzeFloor(truth, robot);
  // The map works in a frame around the world's centre when the world is far from the origin.
  map_ = std::make_unique<map::OccupancyMap>(options.map,
                                             map::chooseFrameOrigin(truth.bounds(), options.map));
  sensor_ = map::standingSensorPosition(*map_, robot, truth.start().x, truth.start().y,
                                        floor_.start_ground_z);
  sensor::SimulatedLidar lidar(truth.grid(), sensor::lidarConfigFor(truth));
  sensor::Scan scan;
  for (int i = 0; i < options.scans; ++i) {
    lidar.scan(sensor_, truth.start().yaw, scan, i * lidar.scanPeriod());
    map_->insertScan(scan.points, scan.origin);
  }
  map::insertRobotFootprint(*map_, robot, sensor_);
  classifier_ = std::make_shared<map::StateClassifier>(*map_, robot);
  start_state_ = classifier_->classify(sensor_, truth.start().yaw);

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  const Aabb b = truth.bounds();
  ob::RealVectorBounds bounds(3);
  for (int a = 0; a < 3; ++a) {
    bounds.setLow(a, b.min[a]);
    bounds.setHigh(a, b.max[a] + robot.sensor_height);
  }
  space->setBounds(bounds);
  si_ = std::make_shared<ob::SpaceInformation>(space);
  planners::installClassifier(si_, classifier_);
  si_->setup();

  ranker_ = std::make_shared<planners::GainRanker>(
      std::make_shared<gain::ExplorationRanker>(*map_, options.planner.gain, options.planner.hull));
  planner_ = std::make_shared<planners::ExplorationRRG>(si_);
  // One window for the planner and the gain, also for options built in code.
  const auto params =
      config::plannerParamsWithWindow(options.planner.planner_params, options.planner.gain);
  if (!planner_->params().setParams(params, /*ignoreUnknown=*/false)) {
    throw ConfigError("planner: unknown or malformed parameter");
  }
  planner_->setMode(planners::ExplorationRRG::Mode::kExploration);
  planner_->setRanker(ranker_);
  planner_->setSeed(options.seed);
  pdef_ = std::make_shared<ob::ProblemDefinition>(si_);
  ob::ScopedState<> start(space);
  start = std::vector<double>{sensor_.x(), sensor_.y(), sensor_.z()};
  pdef_->addStartState(start);
  pdef_->setGoal(std::make_shared<planners::ExplorationGoal>(si_));
  planner_->setProblemDefinition(pdef_);
  planner_->setup();
}

ob::PlannerStatus PlanSession::plan() {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ob::PlannerStatus status = planner_->solve(options_.time_s);
  plan_ms_ = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  path_.clear();
  // Only an exact solution leads to a viewpoint (a node with a positive score).
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    if (const auto p = pdef_->getSolutionPath()) {
      for (const ob::State* s : p->as<ompl::geometric::PathGeometric>()->getStates()) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        path_.emplace_back(v[0], v[1], v[2]);
      }
    }
  }
  return status;
}

}  // namespace gg::tools
