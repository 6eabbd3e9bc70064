#include "gg/planners/problem_benchmark.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "gg/bench/benchmark_log.h"
#include "gg/common/error.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"

namespace gg::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {

// One ExplorationRRG configuration: the planner and the ranker whose timings it reports.
struct ExplorationConfig {
  std::shared_ptr<ExplorationRRG> planner;
  std::shared_ptr<GainRanker> ranker;
  int runs = 0;
};

std::shared_ptr<ExplorationRRG> makeExplorationRRG(const ob::SpaceInformationPtr& si,
                                                   const ProblemBenchmarkInput& in,
                                                   gain::GainMethod method,
                                                   std::shared_ptr<GainRanker>& ranker_out) {
  gain::GainConfig g = in.local.gain;
  g.method = method;
  ranker_out = std::make_shared<GainRanker>(
      std::make_shared<gain::ExplorationRanker>(*in.map, g, in.local.hull));
  auto p = std::make_shared<ExplorationRRG>(si);
  if (!p->params().setParams(in.local.planner_params, /*ignoreUnknown=*/false)) {
    throw ConfigError("planner: unknown or malformed parameter (see the log above)");
  }
  // The window the gain counts in, as in the exploration (LocalStage).
  p->setWindowHalfX(g.window_half_extent_m.x());
  p->setWindowHalfY(g.window_half_extent_m.y());
  p->setMode(ExplorationRRG::Mode::kExploration);
  p->setRanker(ranker_out);
  p->setName(method == gain::GainMethod::kGraph ? "ExplorationRRG_GraphGain"
                                                : "ExplorationRRG_UnknownGain");
  return p;
}

}  // namespace

ProblemBenchmarkResult benchmarkProblem(const ProblemBenchmarkInput& in) {
  const bench::PlannerProblem& pr = *in.problem;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds b(2);
  for (int a = 0; a < 2; ++a) {
    b.setLow(a, pr.bounds.min[a]);
    b.setHigh(a, pr.bounds.max[a]);
  }
  space->setBounds(b);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  installClassifier(si, in.classifier, pr.ground_z);
  ob::ScopedState<> start(space);
  start = std::vector<double>{pr.sensor.x(), pr.sensor.y()};
  ss.setStartState(start);
  if (pr.viewpoint) {
    auto goal = std::make_shared<ob::GoalState>(si);
    ob::ScopedState<> g(space);
    g = std::vector<double>{pr.viewpoint->x(), pr.viewpoint->y()};
    goal->setState(g);
    goal->setThreshold(in.bench.goal_tolerance_m);
    ss.setGoal(goal);
  } else {
    ss.setGoal(std::make_shared<ExplorationGoal>(si));
  }

  ProblemBenchmarkResult out;
  std::map<const ob::Planner*, ExplorationConfig> exploration;
  std::vector<ob::PlannerPtr> planners;
  for (const std::string& name : in.bench.planners) {
    if (name == "graph_gain" || name == "unknown_gain") {
      ExplorationConfig c;
      c.planner = makeExplorationRRG(
          si, in, name == "graph_gain" ? gain::GainMethod::kGraph : gain::GainMethod::kUnknown,
          c.ranker);
      planners.push_back(c.planner);
      exploration[c.planner.get()] = c;
      continue;
    }
    // The stock planners need a place to go: the viewpoint the deciding gain chose.
    if (!pr.viewpoint) {
      out.skipped.push_back(name);
      continue;
    }
    if (name == "rrt") planners.push_back(std::make_shared<og::RRT>(si));
    if (name == "rrt_connect") planners.push_back(std::make_shared<og::RRTConnect>(si));
    if (name == "prm") planners.push_back(std::make_shared<og::PRM>(si));
  }
  out.planners = static_cast<int>(planners.size());
  if (planners.empty()) return out;
  ss.setPlanner(planners.front());  // so that ss.setup() allocates no default planner

  ot::Benchmark bm(ss, pr.name());
  bm.addExperimentParameter("world", "TEXT", pr.world);
  bm.addExperimentParameter("method", "TEXT", pr.method);
  bm.addExperimentParameter("iteration", "INTEGER", std::to_string(pr.iteration));
  bm.addExperimentParameter("sim_time", "REAL", bench::formatReal(pr.sim_time_s));
  bm.addExperimentParameter("window_half_x", "REAL", bench::formatReal(pr.window_half.x()));
  bm.addExperimentParameter("window_half_y", "REAL", bench::formatReal(pr.window_half.y()));
  bm.addExperimentParameter("map_resolution", "REAL", bench::formatReal(pr.resolution));
  bm.addExperimentParameter("robot_radius", "REAL", bench::formatReal(in.robot_radius));
  bm.addExperimentParameter("seed_nodes", "INTEGER", std::to_string(pr.seeds.size()));
  bm.addExperimentParameter("carried_vch", "INTEGER", std::to_string(pr.carried_vch.size()));
  bm.addExperimentParameter("has_viewpoint", "BOOLEAN", pr.viewpoint ? "1" : "0");
  for (const ob::PlannerPtr& p : planners) bm.addPlanner(p);

  bm.setPreRunEvent([&](const ob::PlannerPtr& p) {
    auto it = exploration.find(p.get());
    if (it == exploration.end()) return;
    ExplorationConfig& c = it->second;
    // Benchmark cleared the planner: pose the saved iteration again.
    c.planner->setSeedNodes(pr.seeds);
    c.planner->setCarriedVch(pr.carried_vch);
    c.planner->setSeed(in.bench.seed + static_cast<unsigned>(c.runs++));
    gain::ExplorationRanker& r = c.ranker->ranker();
    if (pr.exploration_direction) {
      r.setExplorationDirection(*pr.exploration_direction);
    } else {
      r.clearExplorationDirection();
    }
    c.ranker->resetTotals();
  });
  bm.setPostRunEvent([&](const ob::PlannerPtr& p, ot::Benchmark::RunProperties& run) {
    auto it = exploration.find(p.get());
    if (it == exploration.end()) return;
    const GainRanker& g = *it->second.ranker;
    const gain::RankingTimings& t = g.totals();
    run["hull time REAL"] = bench::formatReal(1e-3 * t.hull_ms);
    run["gain time REAL"] = bench::formatReal(1e-3 * (t.gain_ms + t.score_ms));
    run["ranking time REAL"] = bench::formatReal(1e-3 * t.total_ms);
    // The tree's share of the run: growth, motion checks, seeds (the run's time minus rankings).
    const auto time = run.find("time REAL");
    if (time != run.end()) {
      run["tree time REAL"] =
          bench::formatReal(std::max(0.0, std::atof(time->second.c_str()) - 1e-3 * t.total_ms));
    }
    run["rankings INTEGER"] = std::to_string(g.rankings());
    const gain::RankingResult& r = g.lastResult();
    run["hull vertices INTEGER"] = std::to_string(r.hull_vertices);
    const ExplorationTree& tree = it->second.planner->getExplorationTree();
    const bool best = r.best >= 0 && static_cast<std::size_t>(r.best) < tree.nodes.size() &&
                      r.volumetric_gain.size() == tree.nodes.size();
    run["best gain REAL"] = best ? bench::formatReal(r.volumetric_gain[r.best]) : "0";
    run["best score REAL"] = best ? bench::formatReal(r.best_score) : "0";
    // How far this run's choice lies from the exploration's (x/y, m); empty without either.
    run["viewpoint distance REAL"] =
        best && pr.viewpoint
            ? bench::formatReal((tree.nodes[r.best].position - *pr.viewpoint).head<2>().norm())
            : "";
  });

  ot::Benchmark::Request req(in.bench.time_limit_s, in.bench.memory_limit_mb,
                             static_cast<unsigned>(in.bench.runs), in.bench.progress_period_s,
                             /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                             /*simplify=*/false);
  bm.benchmark(req);
  std::ostringstream log;
  if (!bm.saveResultsToStream(log)) throw InputError(pr.name() + ": the benchmark recorded no run");
  // Debian's OMPL leaves the version empty; Planner Arena's version views need one word.
  std::string text = log.str();
  const std::size_t eol = text.find('\n');
  out.log = "OMPL version " + in.version + text.substr(eol == std::string::npos ? 0 : eol);
  return out;
}

}  // namespace gg::planners
