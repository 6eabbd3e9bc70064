// ExplorationRRG throughput on the default world's LiDAR map snapshot, side by side with OMPL's
// stock RRT using the same validity checker and motion validator, the cost split of one
// extension attempt (sampling, nearest neighbour, motion classification), and goal mode against
// RRT on the acceptance test's random queries (tests/planners/goal_problems.h): mean solve time
// per query and the exact fraction, and the global stage's reach plan. Build RelWithDebInfo or
// Release; never benchmark Debug builds.
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "map_snapshot.h"
#include "planners/goal_problems.h"
#include <benchmark/benchmark.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNAT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/reach_planner.h"

namespace {

using namespace gg;
namespace ob = ompl::base;

// Scores no node: the planner runs to its node budget or the time limit.
class NoGainRanker : public planners::ViewpointRanker {
 public:
  std::vector<double> scoreNodes(const ExplorationTree& tree) override {
    return std::vector<double>(tree.nodes.size(), 0.0);
  }
};

// A 2-D space over the 30 m x 30 m window around the start, with graphgain's classifier.
ob::SpaceInformationPtr makeSpace(const bench::MapSnapshot& s) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  b.setLow(0, s.sensor.x() - 15.0);
  b.setHigh(0, s.sensor.x() + 15.0);
  b.setLow(1, s.sensor.y() - 15.0);
  b.setHigh(1, s.sensor.y() + 15.0);
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  // Aliasing shared_ptr: the snapshot owns the classifier for the whole process.
  planners::installClassifier(
      si, std::shared_ptr<const map::StateClassifier>(std::shared_ptr<void>(), s.classifier.get()),
      s.floor.start_ground_z);
  si->setup();
  return si;
}

ob::ProblemDefinitionPtr makeProblem(const ob::SpaceInformationPtr& si, const Vec3& start) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> st(si->getStateSpace());
  st = std::vector<double>{start.x(), start.y()};
  pdef->addStartState(st);
  pdef->setGoal(std::make_shared<planners::ExplorationGoal>(si));
  return pdef;
}

// Runs `planner` for a fixed time per benchmark iteration and reports extension attempts (RRT:
// one motion check per iteration) per second.
void runFor(benchmark::State& state, const ob::SpaceInformationPtr& si, ob::Planner& planner,
            const std::function<double()>& attempts) {
  const double budget = 0.2;
  double total = 0.0, seconds = 0.0;
  for (auto _ : state) {
    planner.clear();
    si->getMotionValidator()->resetMotionCounter();
    const auto t0 = std::chrono::steady_clock::now();
    planner.solve(budget);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total += attempts();
  }
  state.counters["attempts_per_s"] = total / seconds;
}

void BM_ExplorationRRGAttempts(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  auto si = makeSpace(s);
  planners::ExplorationRRG planner(si);
  planner.setMode(planners::ExplorationRRG::Mode::kExploration);
  planner.setRanker(std::make_shared<NoGainRanker>());
  planner.setMaxNewNodes(5000);  // run for the whole time budget
  planner.setMinNewNodesWithGain(5000);
  planner.setProblemDefinition(makeProblem(si, s.sensor));
  planner.setup();
  runFor(state, si, planner, [&] {
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    return std::stod(data.properties["iterations INTEGER"]);
  });
  state.counters["graph_states"] = static_cast<double>(planner.getExplorationTree().nodes.size());
}
BENCHMARK(BM_ExplorationRRGAttempts)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_OmplRRTAttempts(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  auto si = makeSpace(s);
  ompl::geometric::RRT planner(si);
  planner.setRange(planners::kDsvpMaxExtension);  // as ExplorationRRG extends
  planner.setGoalBias(0.0);
  planner.setProblemDefinition(makeProblem(si, s.sensor));
  planner.setup();
  runFor(state, si, planner, [&] {
    const auto& mv = si->getMotionValidator();
    return static_cast<double>(mv->getValidMotionCount() + mv->getInvalidMotionCount());
  });
}
BENCHMARK(BM_OmplRRTAttempts)->Unit(benchmark::kMillisecond)->Iterations(5);

// The cost split of one attempt.
void BM_SplitSampleDisc(benchmark::State& state) {
  ompl::RNG rng;
  rng.setLocalSeed(1);
  double x = 0.0;
  for (auto _ : state) {
    const double r = 21.2 * std::sqrt(rng.uniform01());
    const double a = rng.uniformReal(-M_PI, M_PI);
    x += r * std::cos(a) + r * std::sin(a);
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_SplitSampleDisc);

void BM_SplitNearestOf200(benchmark::State& state) {
  ompl::NearestNeighborsGNAT<Vec2*> nn;
  nn.setDistanceFunction([](const Vec2* a, const Vec2* b) { return (*a - *b).norm(); });
  std::vector<Vec2> pts(200), queries(1024);
  ompl::RNG rng;
  rng.setLocalSeed(2);
  for (Vec2& p : pts) p = Vec2(rng.uniformReal(-15, 15), rng.uniformReal(-15, 15));
  for (Vec2& p : queries) p = Vec2(rng.uniformReal(-15, 15), rng.uniformReal(-15, 15));
  for (Vec2& p : pts) nn.add(&p);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(nn.nearest(&queries[i++ & 1023]));
}
BENCHMARK(BM_SplitNearestOf200);

void BM_SplitClassifyMotion1m(benchmark::State& state) { bench::classifyMotionLoop(state); }
BENCHMARK(BM_SplitClassifyMotion1m);

// Goal mode: every query of a problem family once per benchmark iteration; range(0) picks the
// family, range(1) the planner (0 ExplorationRRG, 1 RRT).
void BM_GoalQueries(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const int queries = 60;
  const test::GoalProblem problems[] = {test::circles2d(queries, 1), test::maze2d(queries, 2),
                                        test::balls3d(queries, 3), test::circlesSE2(queries, 14)};
  const test::GoalProblem& p = problems[state.range(0)];
  const ob::PlannerAllocator rrt = [](const ob::SpaceInformationPtr& si) {
    return ob::PlannerPtr(std::make_shared<ompl::geometric::RRT>(si));
  };
  auto ss = test::goalSetup(p, state.range(1) == 0 ? planners::allocExplorationRRG : rrt);
  double seconds = 0.0;
  int exact = 0, runs = 0;
  for (auto _ : state) {
    for (const auto& q : p.queries) {
      const test::QueryOutcome o = test::runQuery(*ss, q.first, q.second, 1.0);
      seconds += o.seconds;
      exact += o.exact ? 1 : 0;
      ++runs;
    }
  }
  state.SetLabel(p.name + (state.range(1) == 0 ? " ExplorationRRG" : " RRT"));
  state.counters["mean_query_ms"] = 1e3 * seconds / runs;
  state.counters["exact_fraction"] = static_cast<double>(exact) / runs;
}
BENCHMARK(BM_GoalQueries)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

// The global stage's reach plan (planners::ReachPlanner, shipped settings) on the snapshot:
// range(0) = 0 to each of the free states 5.5 m from the start found on 36 bearings (the map
// holds a way to most), 1 to points 15 m off on the same bearings, outside what the snapshot's
// scans observed, where a plan spends its whole attempt budget. Counters: the mean wall time
// and attempts of one plan, and the fraction that found a way.
void BM_ReachPlan(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  const map::RobotConfig& robot = s.classifier->robot();
  auto classifier = std::make_shared<map::StateClassifier>(*s.map, robot);
  Aabb bounds = s.truth.bounds();
  bounds.max.z() += robot.sensor_height;
  const bool far = state.range(0) == 1;
  std::vector<Vec3> targets;
  for (int k = 0; k < 36; ++k) {
    const double a = k * 2.0 * M_PI / 36.0;
    const Vec3 p = s.sensor + (far ? 15.0 : 5.5) * Vec3(std::cos(a), std::sin(a), 0.0);
    if (far || classifier->classify(p).state == map::StateClass::kFree) targets.push_back(p);
  }
  planners::ReachPlanner planner(classifier, bounds, planners::ReachPlannerConfig(), 1);
  double ms = 0.0, attempts = 0.0, found = 0.0, plans = 0.0;
  for (auto _ : state) {
    for (const Vec3& t : targets) {
      const planners::ReachPlan r = planner.plan(s.sensor, t, 1.0, robot.max_step + 0.5);
      ms += r.solve_ms;
      attempts += r.attempts;
      found += r.status == planners::ReachPlan::Status::kReached ? 1.0 : 0.0;
      plans += 1.0;
    }
  }
  state.SetLabel(far ? "unobserved, 15 m" : "observed free, 5.5 m");
  state.counters["plans"] = static_cast<double>(targets.size());
  state.counters["mean_plan_ms"] = ms / plans;
  state.counters["mean_attempts"] = attempts / plans;
  state.counters["found_fraction"] = found / plans;
}
BENCHMARK(BM_ReachPlan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
