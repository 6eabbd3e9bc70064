#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "plan_picture.h"
#include "plan_session.h"
#include <ompl/util/Console.h>

#include "gg/gain/gain_config.h"

namespace gg::tools {

namespace ob = ompl::base;

namespace {

// OMPL's status says what was found; a graph that stopped growing on one of the planner's own
// rules with no node to lead to is TIMEOUT to OMPL, which misreads DSVP's attempt guard on a
// graph that cannot grow (1 state after 1.6 ms) as a time-out. The rule is then the status.
std::string statusText(const ob::PlannerStatus& status, const planners::ExplorationRRG& planner) {
  using Stop = planners::ExplorationRRG::StopReason;
  const Stop stop = planner.getStopReason();
  const std::string rule = planners::ExplorationRRG::toString(stop);
  if (status == ob::PlannerStatus::TIMEOUT && stop != Stop::kTerminated && stop != Stop::kNone) {
    return rule + " (the graph stopped growing; OMPL status " + status.asString() + ")";
  }
  return status.asString() + " (stopped: " + rule + ")";
}

}  // namespace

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
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const world::GroundTruth truth = config::loadWorld(o->world.config, o->world.overrides(*cmd));
    PlanSessionOptions options;
    if (o->floor == "assume_level") {
      options.robot.unobserved_floor = map::RobotConfig::UnobservedFloor::kAssumeLevel;
    }
    if (!o->planner_config.empty()) options.planner = config::loadPlannerFile(o->planner_config);
    if (!o->gain.empty()) options.planner.gain.method = gain::parseGainMethod(o->gain);
    options.scans = o->scans;
    options.seed = o->seed;
    options.time_s = o->time;
    PlanSession session(truth, options);
    const Vec3& sensor = session.sensor();
    if (session.startState().state != map::StateClass::kFree) {
      std::fprintf(stderr,
                   "graphgain plan: nothing to plan: the start (%.2f, %.2f, %.2f) is not valid "
                   "in the robot's map after %d scans and its footprint: %s\n",
                   sensor.x(), sensor.y(), sensor.z(), o->scans,
                   map::describe(session.startState(), options.robot).c_str());
      return kExitNothingToPlan;
    }
    const ob::PlannerStatus status = session.plan();
    const double plan_ms = session.planMilliseconds();
    const planners::ExplorationRRG& planner = session.planner();
    const map::OccupancyMap& map = session.map();
    planners::GainRanker& ranker = session.ranker();
    const ExplorationTree& tree = planner.getExplorationTree();
    const gain::RankingResult& r = ranker.lastResult();
    const config::PlannerFile& file = options.planner;
    std::size_t labels[4] = {0, 0, 0, 0};
    for (const ExpansionFailure& f : tree.failures) ++labels[static_cast<int>(f.label)];
    // The picture draws the returned path only when it leads to a viewpoint (a node with a
    // positive score), so picture and printout always agree.
    const bool found = status == ob::PlannerStatus::EXACT_SOLUTION && r.best >= 0;
    const std::vector<Vec3> path = found ? session.path() : std::vector<Vec3>();
    std::filesystem::create_directories(o->out);
    const std::string png = (std::filesystem::path(o->out) / "plan.png").string();
    io::writePng(png, drawPlan(map, tree, ranker.ranker().lastHull(), path,
                               planner.getWindowHalfX() + 1.0, 20.0));
    std::printf("world:            %s, start (%.2f, %.2f, %.2f), %d scans, floor policy %s\n",
                truth.name().c_str(), sensor.x(), sensor.y(), sensor.z(), o->scans,
                o->floor.c_str());
    const std::string status_text = statusText(status, planner);
    std::printf("planner:          %s, %zu graph states, %zu edges\n", status_text.c_str(),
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
                   "graph states: %s\n",
                   tree.nodes.size(), status_text.c_str());
      return kExitNothingToPlan;
    }
    return 0;
  };
}

}  // namespace gg::tools
