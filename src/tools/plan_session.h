#ifndef GG_TOOLS_PLAN_SESSION_H_
#define GG_TOOLS_PLAN_SESSION_H_

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include "gg/config/planner_loader.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"

namespace gg::tools {

/// Settings of one local planning iteration at a world's start (what `graphgain plan` runs).
struct PlanSessionOptions {
  map::RobotConfig robot;
  map::MapConfig map;
  config::PlannerFile planner;  ///< Planner parameters, gain and hull settings.
  int scans = 2;                ///< LiDAR scans at the start (two make walls occupied).
  unsigned seed = 1;            ///< Planner seed.
  double time_s = 5.0;          ///< Planning time limit.
};

/// One local planning iteration at the start of a ground truth, end to end with the real parts:
/// the reachable-floor analysis finds the start's ground, the robot's OctoMap (in a frame chosen
/// for the world's extent) receives `scans` LiDAR scans from the sensor standing on the map's
/// quantised ground plus the robot's footprint knowledge, and ExplorationRRG with the gain
/// module's ranker grows its graph in the 3-D state space over the world bounds.
/// The tool and the tests share it, so what is tested is what the tool runs.
class PlanSession {
 public:
  /// Loads nothing; builds the map and scans. @throws ConfigError / InputError on bad input
  /// (start not standable in the ground truth, world beyond the map's range, bad parameters).
  PlanSession(const world::GroundTruth& truth, const PlanSessionOptions& options);

  /// The start's state in the robot's map before planning (free unless something is wrong).
  const map::StateResult& startState() const { return start_state_; }
  /// Plans once (call only when startState() is free).
  ompl::base::PlannerStatus plan();

  const world::FloorAnalysis& floor() const { return floor_; }
  const map::OccupancyMap& map() const { return *map_; }
  const map::StateClassifier& classifier() const { return *classifier_; }
  const Vec3& sensor() const { return sensor_; }
  const planners::ExplorationRRG& planner() const { return *planner_; }
  planners::GainRanker& ranker() { return *ranker_; }
  /// States of the returned solution path (world frame); empty without an exact solution.
  const std::vector<Vec3>& path() const { return path_; }
  double planMilliseconds() const { return plan_ms_; }

 private:
  world::FloorAnalysis floor_;
  std::unique_ptr<map::OccupancyMap> map_;
  Vec3 sensor_ = Vec3::Zero();
  std::shared_ptr<map::StateClassifier> classifier_;
  map::StateResult start_state_;
  ompl::base::SpaceInformationPtr si_;
  ompl::base::ProblemDefinitionPtr pdef_;
  std::shared_ptr<planners::GainRanker> ranker_;
  std::shared_ptr<planners::ExplorationRRG> planner_;
  PlanSessionOptions options_;
  std::vector<Vec3> path_;
  double plan_ms_ = 0.0;
};

}  // namespace gg::tools

#endif  // GG_TOOLS_PLAN_SESSION_H_
