// One exploration iteration of ExplorationRRG with the gain module's ranker (Graph Gain), timed
// end to end: the demo's first iteration (`graphgain plan --config
// configs/worlds/indoor_corridors.yaml --gain graph`: two LiDAR scans at the start, footprint
// knowledge, DSVP's floor assumption) and the shared map snapshot (scans from 20 poses within
// 6 m of the start) with a 6 m window that the graph fills: a saturated window.
// The argument is saturation_attempts (100000 leaves only DSVP's guard,
// kDsvpAttemptGuardFactor x (nodes + 1) attempts).
// Counters: graph nodes, failure records, failed attempts, the chosen node's Graph Gain and
// score, and its Unknown Gain (visible unknown volume, independent of the hull) as a quality
// check. Build RelWithDebInfo or Release; never benchmark Debug builds.
#include <memory>
#include <string>

#include "map_snapshot.h"
#include <benchmark/benchmark.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "gg/config/world_loader.h"
#include "gg/gain/gain_factory.h"
#include "gg/map/robot_footprint.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"
#include "gg/sensor/simulated_lidar.h"

namespace {

using namespace gg;
namespace ob = ompl::base;

// A robot map and the start's sensor position.
struct Scenario {
  std::unique_ptr<map::OccupancyMap> map;
  std::shared_ptr<map::StateClassifier> classifier;
  Aabb bounds;
  Vec3 sensor = Vec3::Zero();
};

// The demo's first iteration, as graphgain plan builds it.
const Scenario& demo() {
  static const Scenario s = [] {
    Scenario out;
    const world::GroundTruth truth =
        config::loadWorld(std::string(GG_CONFIGS_DIR) + "/worlds/indoor_corridors.yaml");
    map::RobotConfig robot;
    robot.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;
    const world::FloorAnalysis floor = world::analyzeFloor(truth, robot);
    out.map = std::make_unique<map::OccupancyMap>(
        map::MapConfig(), map::chooseFrameOrigin(truth.bounds(), map::MapConfig()));
    out.sensor = map::standingSensorPosition(*out.map, robot, truth.start().x, truth.start().y,
                                             floor.start_ground_z);
    sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    sensor::Scan scan;
    for (int i = 0; i < 2; ++i) {
      lidar.scan(out.sensor, truth.start().yaw, scan, i * lidar.scanPeriod());
      out.map->insertScan(scan.points, scan.origin);
    }
    map::insertRobotFootprint(*out.map, robot, out.sensor);
    out.classifier = std::make_shared<map::StateClassifier>(*out.map, robot);
    out.bounds = truth.bounds();
    out.bounds.max.z() += robot.sensor_height;
    return out;
  }();
  return s;
}

void runIteration(benchmark::State& state, const map::OccupancyMap& map,
                  const std::shared_ptr<const map::StateClassifier>& classifier, const Aabb& bounds,
                  const Vec3& sensor, double window_half) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int a = 0; a < 3; ++a) {
    b.setLow(a, bounds.min[a]);
    b.setHigh(a, bounds.max[a]);
  }
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  planners::installClassifier(si, classifier);
  si->setup();
  gain::GainConfig config;
  config.method = gain::GainMethod::kGraph;
  config.window_half_extent_m = Vec3(window_half, window_half, config.window_half_extent_m.z());
  auto ranker = std::make_shared<planners::GainRanker>(
      std::make_shared<gain::ExplorationRanker>(map, config));
  gain::GainConfig unknown_config;
  unknown_config.method = gain::GainMethod::kUnknown;
  const auto unknown = gain::makeGainEvaluator(map, unknown_config);
  planners::ExplorationRRG planner(si);
  planner.setMode(planners::ExplorationRRG::Mode::kExploration);
  planner.setRanker(ranker);
  planner.setSaturationAttempts(static_cast<unsigned>(state.range(0)));
  planner.setWindowHalfX(window_half);
  planner.setWindowHalfY(window_half);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  start = std::vector<double>{sensor.x(), sensor.y(), sensor.z()};
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<planners::ExplorationGoal>(si));
  planner.setProblemDefinition(pdef);
  planner.setup();
  const auto& mv = si->getMotionValidator();
  for (auto _ : state) {
    mv->resetMotionCounter();
    planner.clear();
    pdef->clearSolutionPaths();
    planner.setSeed(1);  // graphgain plan's default seed: every run plans the same iteration
    planner.solve(5.0);
  }
  const gain::RankingResult& r = ranker->lastResult();
  state.counters["nodes"] = static_cast<double>(planner.getExplorationTree().nodes.size());
  state.counters["failure_records"] =
      static_cast<double>(planner.getExplorationTree().failures.size());
  state.counters["failed_attempts"] = static_cast<double>(planner.getFailedAttempts());
  state.counters["valid_motions"] = static_cast<double>(mv->getValidMotionCount());
  state.counters["invalid_motions"] = static_cast<double>(mv->getInvalidMotionCount());
  state.counters["best_node"] = r.best;
  state.counters["best_graph_gain_m3"] = r.best >= 0 ? r.volumetric_gain[r.best] : 0.0;
  state.counters["best_score"] = r.best_score;
  if (r.best >= 0) {
    gain::GainContext context;
    unknown->prepare(context);
    state.counters["best_unknown_gain_m3"] =
        unknown->evaluate(planner.getExplorationTree().nodes[r.best].position).volume_m3;
  }
}

void BM_DemoFirstIteration(benchmark::State& state) {
  const Scenario& s = demo();
  s.classifier->setFastPaths(state.range(1) != 0);
  runIteration(state, *s.map, s.classifier, s.bounds, s.sensor, 15.0);
  s.classifier->setFastPaths(true);
}
// range(0): saturation_attempts values; range(1): the classifier's exact fast paths (voxel broad
// phase before FCL, per-motion voxel memo): on; off once at the default K, side by side. Five
// repetitions each (medians reported).
void saturationSweep(benchmark::internal::Benchmark* b) {
  for (const int k : {500, 2000, 4000, 10000, 100000}) b->Args({k, 1});
  b->Args({10000, 0});
  b->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
}
BENCHMARK(BM_DemoFirstIteration)->Apply(saturationSweep);

void BM_SnapshotIteration(benchmark::State& state) {
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  const Aabb bounds{s.sensor - Vec3(15.0, 15.0, 5.0), s.sensor + Vec3(15.0, 15.0, 5.0)};
  s.classifier->setFastPaths(state.range(1) != 0);
  runIteration(
      state, *s.map,
      std::shared_ptr<const map::StateClassifier>(std::shared_ptr<void>(), s.classifier.get()),
      bounds, s.sensor, 6.0);
  s.classifier->setFastPaths(true);
}
BENCHMARK(BM_SnapshotIteration)->Apply(saturationSweep);

}  // namespace

BENCHMARK_MAIN();
