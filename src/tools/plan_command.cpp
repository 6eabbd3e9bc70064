#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "plan_picture.h"
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gg/common/error.h"
#include "gg/config/planner_loader.h"
#include "gg/gain/gain_config.h"
#include "gg/map/robot_footprint.h"
#include "gg/map/state_classifier.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/reachability.h"

namespace gg::tools {

namespace ob = ompl::base;

Command addPlanCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "One local planning iteration at the start: LiDAR scans, ExplorationRRG, hull and "
      "gain ranking; writes plan.png");
  struct Options {
    WorldOptions world;
    std::string out, gain, floor = "assume_level", planner_config;
    int scans = 2;
    unsigned seed = 1;
    double time = 5.0;
  };
  auto o = std::make_shared<Options>();
  o->world.add(*cmd);
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_option("--planner-config", o->planner_config,
                  "Planner, gain and hull YAML (configs/planner/); defaults: DSVP indoor")
      ->check(CLI::ExistingFile);
  cmd->add_option("--gain", o->gain, "Volumetric gain: graph | unknown (overrides the file)")
      ->check(CLI::IsMember({"graph", "unknown"}));
  cmd->add_option("--floor", o->floor,
                  "Unobserved floor: frontier (strict) | assume_level (DSVP-like)")
      ->check(CLI::IsMember({"frontier", "assume_level"}));
  cmd->add_option("--scans", o->scans, "Scans at the start (two make walls occupied)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Planner seed");
  cmd->add_option("--time", o->time, "Planning time limit (s)")->check(CLI::PositiveNumber);
  return [cmd, o]() {
    using Clock = std::chrono::steady_clock;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const world::GroundTruth truth = config::loadWorld(o->world.config, o->world.overrides(*cmd));
    map::RobotConfig robot;
    if (o->floor == "assume_level") {
      robot.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;
    }
    const world::FloorAnalysis floor = world::analyzeFloor(truth, robot);
    // The map works in a frame around the world's centre when the world is far from the origin.
    map::OccupancyMap map(map::MapConfig(),
                          map::chooseFrameOrigin(truth.bounds(), map::MapConfig()));
    const Vec3 sensor = map::standingSensorPosition(map, robot, truth.start().x, truth.start().y,
                                                    floor.start_ground_z);
    sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    sensor::Scan scan;
    for (int i = 0; i < o->scans; ++i) {
      lidar.scan(sensor, truth.start().yaw, scan, i * lidar.scanPeriod());
      map.insertScan(scan.points, scan.origin);
    }
    map::insertRobotFootprint(map, robot, sensor);
    auto classifier = std::make_shared<map::StateClassifier>(map, robot);
    const map::StateResult start_state = classifier->classify(sensor, truth.start().yaw);
    if (start_state.state != map::StateClass::kFree) {
      std::fprintf(stderr,
                   "graphgain plan: nothing to plan: the start (%.2f, %.2f, %.2f) is not valid "
                   "in the robot's map after %d scans and its footprint: %s\n",
                   sensor.x(), sensor.y(), sensor.z(), o->scans,
                   map::describe(start_state, robot).c_str());
      return kExitNothingToPlan;
    }

    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    const Aabb b = truth.bounds();
    ob::RealVectorBounds bounds(3);
    for (int a = 0; a < 3; ++a) {
      bounds.setLow(a, b.min[a]);
      bounds.setHigh(a, b.max[a] + robot.sensor_height);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    planners::installClassifier(si, classifier);
    si->setup();

    config::PlannerFile file;
    if (!o->planner_config.empty()) file = config::loadPlannerFile(o->planner_config);
    if (!o->gain.empty()) file.gain.method = gain::parseGainMethod(o->gain);
    auto ranker = std::make_shared<planners::GainRanker>(
        std::make_shared<gain::ExplorationRanker>(map, file.gain, file.hull));
    planners::ExplorationRRG planner(si);
    if (!planner.params().setParams(file.planner_params, /*ignoreUnknown=*/false)) {
      throw ConfigError(o->planner_config + ": planner: unknown or malformed parameter");
    }
    planner.setRanker(ranker);
    planner.setSeed(o->seed);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    start = std::vector<double>{sensor.x(), sensor.y(), sensor.z()};
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<planners::ExplorationGoal>(si));
    planner.setProblemDefinition(pdef);
    planner.setup();
    const auto t0 = Clock::now();
    const ob::PlannerStatus status = planner.solve(o->time);
    const double plan_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();

    const ExplorationTree& tree = planner.getExplorationTree();
    const gain::RankingResult& r = ranker->lastResult();
    std::size_t labels[4] = {0, 0, 0, 0};
    for (const ExpansionFailure& f : tree.failures) ++labels[static_cast<int>(f.label)];
    // Only an exact solution leads to a viewpoint (a node with a positive score); the picture
    // draws that path and nothing else, so picture and printout always agree.
    std::vector<Vec3> path;
    const bool found = status == ob::PlannerStatus::EXACT_SOLUTION && r.best >= 0;
    if (const auto p = found ? pdef->getSolutionPath() : nullptr) {
      for (const ob::State* s : p->as<ompl::geometric::PathGeometric>()->getStates()) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        path.emplace_back(v[0], v[1], v[2]);
      }
    }
    std::filesystem::create_directories(o->out);
    const std::string png = (std::filesystem::path(o->out) / "plan.png").string();
    io::writePng(png, drawPlan(map, tree, ranker->ranker().lastHull(), path,
                               planner.getWindowHalfX() + 1.0, 20.0));
    std::printf("world:            %s, start (%.2f, %.2f, %.2f), %d scans, floor policy %s\n",
                truth.name().c_str(), sensor.x(), sensor.y(), sensor.z(), o->scans,
                o->floor.c_str());
    std::printf("planner:          %s, %zu graph states, %zu edges\n", status.asString().c_str(),
                tree.nodes.size(), tree.edges.size());
    std::printf("failures:         %zu occupied, %zu unknown, %zu beyond window\n", labels[1],
                labels[2], labels[3]);
    const std::string gain_label = std::string("gain (") + gain::toString(file.gain.method) + "):";
    if (r.best >= 0) {
      std::printf("%-18shull %zu vertices, best node %d, score %.3f, gain %.2f m^3\n",
                  gain_label.c_str(), r.hull_vertices, r.best, r.best_score,
                  r.volumetric_gain[r.best]);
    } else {
      std::printf("%-18shull %zu vertices, no node with a positive score\n", gain_label.c_str(),
                  r.hull_vertices);
    }
    std::printf(
        "time (ms):        planning %.1f (last ranking: hull %.2f, gain %.2f, score %.2f)\n",
        plan_ms, r.timings.hull_ms, r.timings.gain_ms, r.timings.score_ms);
    std::printf("wrote:            %s\n", png.c_str());
    if (!found) {
      std::fprintf(stderr,
                   "graphgain plan: nothing to plan: no viewpoint with a positive score among %zu "
                   "graph states (%s)\n",
                   tree.nodes.size(), status.asString().c_str());
      return kExitNothingToPlan;
    }
    return 0;
  };
}

}  // namespace gg::tools
