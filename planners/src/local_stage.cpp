#include "gg/planners/local_stage.h"

#include <chrono>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "gg/common/error.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_goal.h"
#include "gg/planners/exploration_rrg.h"
#include "gg/planners/gain_ranker.h"

namespace gg::planners {

namespace ob = ompl::base;

struct LocalStage::Impl {
  LocalStageConfig config;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<GainRanker> gain_ranker;
  std::shared_ptr<ExplorationRRG> planner;
  bool has_graph = false;
  std::optional<VchMemory> memory;  // LocalStageConfig::global_vch_memory
};

namespace {

// Sets `params` on `probe`, naming the key and the problem of the first one it refuses.
void setCheckedParams(ExplorationRRG& probe, const std::map<std::string, std::string>& params) {
  for (const auto& [key, value] : params) {
    if (!probe.params().hasParam(key)) {
      std::string known;
      std::vector<std::string> names;
      probe.params().getParamNames(names);
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      throw ConfigError("planner." + key + ": unknown parameter (ExplorationRRG has " + known +
                        ")");
    }
    bool ok = false;
    std::string why = "not accepted";
    try {
      ok = probe.params().setParam(key, value);
    } catch (const ompl::Exception& e) {
      why = e.what();
    }
    if (!ok) throw ConfigError("planner." + key + ": value '" + value + "' " + why);
  }
}

// A planner on a throw-away space: its parameters, not its planning, are what is asked of it.
std::unique_ptr<ExplorationRRG> probePlanner() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(-1.0, 1.0);
  return std::make_unique<ExplorationRRG>(std::make_shared<ob::SpaceInformation>(space));
}

// The local stage always explores; a config asking for goal mode is a mistake, not a wish.
void requireExplorationMode(const ExplorationRRG& probe,
                            const std::map<std::string, std::string>& params) {
  const auto mode = params.find("mode");
  if (mode != params.end() && probe.getMode() != ExplorationRRG::Mode::kExploration) {
    throw ConfigError("planner.mode: value '" + mode->second +
                      "' not accepted (the local stage runs in exploration mode)");
  }
}

}  // namespace

std::map<std::string, std::string> effectivePlannerParams(
    const std::map<std::string, std::string>& params) {
  const std::unique_ptr<ExplorationRRG> probe = probePlanner();
  // The local stage's planner explores (LocalStage sets the mode).
  probe->setMode(ExplorationRRG::Mode::kExploration);
  setCheckedParams(*probe, params);
  requireExplorationMode(*probe, params);
  std::map<std::string, std::string> out;
  probe->params().getParams(out);
  return out;
}

void validatePlannerParams(const std::map<std::string, std::string>& params) {
  if (params.empty()) return;
  const std::unique_ptr<ExplorationRRG> probe = probePlanner();
  setCheckedParams(*probe, params);
  requireExplorationMode(*probe, params);
}

LocalStage::LocalStage(const map::OccupancyMap& map,
                       std::shared_ptr<map::StateClassifier> classifier, const Aabb& bounds,
                       const LocalStageConfig& config)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.config = config;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int a = 0; a < 3; ++a) {
    b.setLow(a, bounds.min[a]);
    b.setHigh(a, bounds.max[a]);
  }
  space->setBounds(b);
  s.si = std::make_shared<ob::SpaceInformation>(space);
  installClassifier(s.si, std::move(classifier));
  s.si->setup();
  s.gain_ranker = std::make_shared<GainRanker>(
      std::make_shared<gain::ExplorationRanker>(map, config.gain, config.hull));
  s.planner = std::make_shared<ExplorationRRG>(s.si);
  if (!s.planner->params().setParams(config.planner_params, /*ignoreUnknown=*/false)) {
    throw ConfigError("planner: unknown or malformed parameter (see the log above)");
  }
  // One sliding window for the planner and the gain: a window given to the planner must be
  // the gain's, and an absent one is the gain's.
  const double gain_window[2] = {config.gain.window_half_extent_m.x(),
                                 config.gain.window_half_extent_m.y()};
  const double planner_window[2] = {s.planner->getWindowHalfX(), s.planner->getWindowHalfY()};
  const char* const keys[2] = {"window_half_x", "window_half_y"};
  for (int a = 0; a < 2; ++a) {
    if (config.planner_params.count(keys[a]) > 0 && planner_window[a] != gain_window[a]) {
      throw ConfigError(std::string("planner.") + keys[a] + " (" +
                        std::to_string(planner_window[a]) +
                        ") differs from the gain's window_half_extent_m: the planner grows its "
                        "graph in the window the gain counts in");
    }
  }
  s.planner->setWindowHalfX(gain_window[0]);
  s.planner->setWindowHalfY(gain_window[1]);
  s.planner->setMode(ExplorationRRG::Mode::kExploration);
  s.planner->setRanker(s.gain_ranker);
  s.planner->setSeed(config.seed);
  if (config.global_vch_memory) s.memory.emplace(config.hull.downsample_cell);
  s.pdef = std::make_shared<ob::ProblemDefinition>(s.si);
  s.pdef->setGoal(std::make_shared<ExplorationGoal>(s.si));
  s.planner->setProblemDefinition(s.pdef);
}

LocalStage::~LocalStage() = default;

LocalPlan LocalStage::plan(const Vec3& sensor_position, LocalPlanInputs* inputs) {
  Impl& s = *impl_;
  // DSVP's dynamic expansion: the previous graph seeds the new one and its V_ch is carried
  // over (carryOver() keeps both and drops the rest).
  if (s.has_graph) s.planner->carryOver();
  if (s.memory) {
    // The stored points near the new window join what the previous window carries over; the
    // solve's pruning rule crops and relabels them like the rest.
    std::vector<VchPoint> carried = s.planner->getCarriedVch();
    VchWindow window;
    window.centre = sensor_position.head<2>();
    window.half_x = s.planner->getWindowHalfX();
    window.half_y = s.planner->getWindowHalfY();
    window.margin = s.planner->getCarriedVchMargin();
    s.memory->appendNear(window, &carried);
    s.planner->setCarriedVch(std::move(carried));
  }
  s.pdef->clearStartStates();
  s.pdef->clearSolutionPaths();
  ob::ScopedState<> start(s.si->getStateSpace());
  start = std::vector<double>{sensor_position.x(), sensor_position.y(), sensor_position.z()};
  s.pdef->addStartState(start);
  if (!s.planner->isSetup()) s.planner->setup();
  s.gain_ranker->resetTotals();
  if (inputs != nullptr) {
    inputs->sensor = sensor_position;
    inputs->seeds = s.planner->getSeedNodes();
    inputs->carried_vch = s.planner->getCarriedVch();
    inputs->exploration_direction = s.gain_ranker->ranker().explorationDirection();
  }

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const ob::PlannerTerminationCondition ptc =
      ob::timedPlannerTerminationCondition(s.config.time_limit_s);
  const ob::PlannerStatus status = s.planner->solve(ptc);
  LocalPlan out;
  out.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  // The planner stops on its own rules; the condition only fires when the wall-clock safety
  // limit ran out first.
  out.hit_time_limit = ptc.eval();
  out.rankings = s.gain_ranker->totals();
  out.ranking_calls = s.gain_ranker->rankings();
  s.has_graph = !s.planner->getExplorationTree().nodes.empty();
  if (s.memory) s.memory->record(s.planner->getVch());
  if (status == ob::PlannerStatus::INVALID_START) {
    out.status = LocalPlan::Status::kInvalidStart;
    return out;
  }
  const gain::RankingResult& r = s.gain_ranker->lastResult();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || r.best < 0) {
    out.status = LocalPlan::Status::kNoGain;
    return out;
  }
  out.status = LocalPlan::Status::kViewpoint;
  if (const auto p = s.pdef->getSolutionPath()) {
    for (const ob::State* st : p->as<ompl::geometric::PathGeometric>()->getStates()) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      out.path.emplace_back(v[0], v[1], v[2]);
    }
  }
  return out;
}

void LocalStage::adopt(const std::vector<Vec3>& path) {
  impl_->gain_ranker->ranker().setPreviousPath(path);
}

const ExplorationTree& LocalStage::tree() const { return impl_->planner->getExplorationTree(); }

const gain::RankingResult& LocalStage::ranking() const { return impl_->gain_ranker->lastResult(); }

const hull::LabeledPolygon& LocalStage::hull() const {
  return impl_->gain_ranker->ranker().lastHull();
}

const gain::ExplorationRanker& LocalStage::ranker() const { return impl_->gain_ranker->ranker(); }

}  // namespace gg::planners
