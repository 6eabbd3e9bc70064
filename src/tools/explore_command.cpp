// `graphgain explore`: one exploration run of a world, with its metrics, data and pictures.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "commands.h"
#include <ompl/util/Console.h>
#include <unistd.h>

#include "gg/bench/planner_problem.h"
#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/config/explore_loader.h"
#include "gg/config/explore_printer.h"
#include "gg/explore/explore_output.h"
#include "gg/explore/explorer.h"
#include "gg/gain/gain_config.h"

namespace gg::tools {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

void onSignal(int sig) {
  g_signal = sig;
  g_stop = true;
}

// Iterations that get a snapshot: "3,10,42" or "every:N" (0, N, 2N, ...); empty: none.
struct SnapshotPlan {
  std::set<int> list;
  int every = 0;
  bool wants(int i) const { return every > 0 ? i % every == 0 : list.count(i) > 0; }
};

SnapshotPlan parseSnapshots(const std::string& text, const char* option) {
  SnapshotPlan plan;
  if (text.empty()) return plan;
  const auto number = [&text, option](const std::string& s) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || v < 0) {
      throw ConfigError(std::string(option) + " '" + text +
                        "': expected a comma-separated list of iterations or every:N (N > 0)");
    }
    return v;
  };
  if (text.rfind("every:", 0) == 0) {
    plan.every = number(text.substr(6));
    if (plan.every == 0) number("-");
    return plan;
  }
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) plan.list.insert(number(item));
  return plan;
}

// The plotting script: $GG_PLOT_SCRIPT, the source tree's, or the installed one.
std::string plotScript() {
  if (const char* env = std::getenv("GG_PLOT_SCRIPT")) return env;
  for (const char* p :
       {GG_SOURCE_SCRIPTS_DIR "/plot_exploration", GG_INSTALL_SCRIPTS_DIR "/plot_exploration"}) {
    if (fs::exists(p)) return p;
  }
  return "";
}

// Runs the plotting script on the output folder; a missing plotting stack is reported, never
// fatal: the run's data are complete without pictures.
void drawPictures(const std::string& out) {
  const std::string script = plotScript();
  const char* python = "/usr/bin/python3";
  if (script.empty() || !fs::exists(python)) {
    std::fprintf(stderr,
                 "graphgain explore: pictures skipped: %s not found (install python3-matplotlib "
                 "with scripts/setup; the data in %s are complete)\n",
                 script.empty() ? "scripts/plot_exploration" : python, out.c_str());
    return;
  }
  const std::string cmd = std::string(python) + " '" + script + "' '" + out + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr,
                 "graphgain explore: pictures incomplete (plot_exploration exit status %d); the "
                 "data in %s are complete\n",
                 rc, out.c_str());
  }
}

}  // namespace

Command addExploreCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "explore",
      "Explore a world with the simulated robot: local stage (ExplorationRRG + hull + gain), "
      "global relocation, LiDAR; writes metrics.json, CSV data, map.bt and pictures");
  struct Options {
    std::string config, gain, out = "out/explore", snapshots, problems, start;
    double probe_z = 0.0;
    std::vector<std::string> settings;
    unsigned seed = 1;
    double max_sim_time = 0.0;
    bool shadow = false, no_pictures = false, print_config = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--config", o->config, "Exploration YAML (configs/explore/)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--gain", o->gain, "Deciding gain: graph | unknown (overrides the file)")
      ->check(CLI::IsMember({"graph", "unknown"}));
  cmd->add_option("--seed", o->seed, "Planner seed (overrides the file)");
  cmd->add_option("--set", o->settings,
                  "Override a key of the config: KEY=VALUE with a dotted key, e.g. "
                  "planner.max_extension=1.5 (repeatable)");
  cmd->add_option("--start", o->start,
                  "Start pose 'x,y[,yaw]' (overrides the config's and the world's)");
  cmd->add_option("--probe-z", o->probe_z,
                  "Height at or above the start's floor and below anything above it: the storey "
                  "to start on (overrides start.probe_z)");
  cmd->add_option("--out", o->out, "Output folder (created if missing)");
  cmd->add_flag("--shadow-gain", o->shadow,
                "Also evaluate the other gain on every tree (timed, not deciding)");
  cmd->add_option("--snapshots", o->snapshots,
                  "Iterations to snapshot for the Fig. 7 pictures: a list (3,10,42) or every:N");
  cmd->add_option("--save-snapshots", o->problems,
                  "Local iterations whose planning problem to save for graphgain bench planner "
                  "(map.bt, pose, previous graph and V_ch, window) in DIR/problems: a list or "
                  "every:N");
  cmd->add_option("--max-sim-time", o->max_sim_time,
                  "Cap of simulated time in s (overrides loop.max_sim_time_s)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-pictures", o->no_pictures, "Do not run scripts/plot_exploration");
  cmd->add_flag("--print-config", o->print_config,
                "Print the effective configuration (every key, defaults and overrides applied) "
                "as YAML that --config reads back, and exit without exploring");
  return [cmd, o]() {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const SnapshotPlan snapshots = parseSnapshots(o->snapshots, "--snapshots");
    const SnapshotPlan problems = parseSnapshots(o->problems, "--save-snapshots");
    config::Settings settings;
    for (const std::string& s : o->settings) settings.push_back(config::parseSetting(s));
    config::ExploreFile file = config::loadExploreFile(o->config, settings);
    explore::ExploreConfig& c = file.config;
    if (!o->gain.empty()) c.gain.method = gain::parseGainMethod(o->gain);
    if (cmd->count("--seed") > 0) c.seed = o->seed;
    if (o->shadow) c.shadow_gain = true;
    if (cmd->count("--max-sim-time") > 0) c.loop.max_sim_time_s = o->max_sim_time;
    // The start and its storey: the run's key below names them, so the config hash differs.
    std::string start_key;
    if (!o->start.empty()) {
      file.overrides.start = parseStartOption("--start", o->start);
      start_key += "|start=" + o->start;
    }
    if (cmd->count("--probe-z") > 0) {
      if (!std::isfinite(o->probe_z)) throw ConfigError("--probe-z: must be a finite height");
      file.overrides.start_probe_z = o->probe_z;
      start_key += "|probe_z=" + std::to_string(o->probe_z);
    }
    if (o->print_config) {
      c.validate();
      std::fputs(config::exploreFileYaml(file).c_str(), stdout);
      return kExitOk;
    }
    const world::GroundTruth truth = config::loadWorld(file.world, file.overrides);
    explore::Explorer explorer(truth, c);  // validates the start in the ground truth

    fs::create_directories(o->out);
    const fs::path out(o->out);
    // A stale metrics.json would make an unfinished run look complete.
    std::error_code ec;
    fs::remove(out / "metrics.json", ec);
    // Problems of an earlier run in this folder would mix with this run's.
    fs::remove_all(out / "problems", ec);
    fs::create_directories(out / "top");
    writeFileAtomic((out / "top" / "raster.json").string(), explore::rasterJson(truth));
    io::writePng((out / "top" / "truth.png").string(),
                 explore::truthRaster(truth, explorer.floor()));
    // A world of several storeys: one view per storey as well, which the pictures draw side by
    // side.
    const std::size_t storeys = explorer.floor().storeys.size();
    const auto storeyPng = [&out](const char* what, std::size_t k) {
      return (out / "top" / (std::string(what) + "_storey_" + std::to_string(k) + ".png")).string();
    };
    for (std::size_t k = 0; storeys > 1 && k < storeys; ++k) {
      io::writePng(storeyPng("truth", k),
                   explore::truthRaster(truth, explorer.floor(), static_cast<int>(k)));
    }

    const std::string method = gain::toString(c.gain.method);
    const bool tty = isatty(fileno(stderr)) != 0;
    explore::ExploreHooks hooks;
    hooks.stop = &g_stop;
    hooks.progress = [tty](const explore::Progress& p) {
      if (tty) {
        std::fprintf(stderr, "\r  sim %7.1f s | observed %5.1f %% | iteration %5d | %-7s", p.t_s,
                     100.0 * p.observed, p.iteration, explore::toString(p.stage));
      } else if (p.iteration % 50 == 0) {
        std::fprintf(stderr, "graphgain explore: sim %.1f s, observed %.1f %%, iteration %d, %s\n",
                     p.t_s, 100.0 * p.observed, p.iteration, explore::toString(p.stage));
      }
    };
    hooks.wants_snapshot = [snapshots](int i) { return snapshots.wants(i); };
    hooks.snapshot = [&](const explore::SnapshotView& v) {
      char name[32];
      std::snprintf(name, sizeof(name), "iter_%05d", v.record.iteration);
      explore::writeSnapshot((out / "snapshots" / name).string(), v, truth, explorer.floor(),
                             c.robot, method);
    };
    const std::string config_text = explore::readFileBytes(o->config);
    hooks.wants_problem = [problems](int i) { return problems.wants(i); };
    hooks.problem = [&](const explore::ProblemView& v) {
      bench::PlannerProblem p;
      p.world = truth.name();
      p.config_file = o->config;
      p.config_hash = explore::fnv1a(config_text);
      p.method = method;
      p.seed = c.seed;
      p.iteration = v.record.iteration;
      p.sim_time_s = v.record.t_s;
      p.sensor = v.inputs.sensor;
      p.yaw = v.yaw;
      p.ground_z = v.inputs.sensor.z() - c.robot.sensor_height;
      p.bounds = v.bounds;
      p.window_half = c.gain.window_half_extent_m;
      p.frame_origin = v.map.frameOrigin();
      p.resolution = v.map.resolution();
      p.seeds = v.inputs.seeds;
      p.carried_vch = v.inputs.carried_vch;
      p.exploration_direction = v.inputs.exploration_direction;
      p.viewpoint = v.viewpoint;
      p.settings = settings;
      const fs::path dir = out / "problems" / p.name();
      fs::create_directories(dir);
      // problem.yaml last: a folder without it is not a problem.
      fs::remove(dir / "problem.yaml");
      v.map.writeBinary((dir / p.map_file).string());
      writeFileAtomic((dir / "problem.yaml").string(), bench::plannerProblemYaml(p));
    };
    g_stop = false;
    g_signal = 0;
    auto old_int = std::signal(SIGINT, onSignal);
    auto old_term = std::signal(SIGTERM, onSignal);
    const explore::ExploreResult r = explorer.run(hooks);
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    if (tty) std::fprintf(stderr, "\n");

    explore::RunInfo info;
    info.method = method;
    info.world = truth.name();
    info.config_file = o->config;
    info.seed = c.seed;
    info.shadow_gain = c.shadow_gain;
    std::string run_key =
        method + "|" + std::to_string(c.seed) + "|" + std::to_string(c.loop.max_sim_time_s);
    for (const auto& [key, value] : settings) run_key += "|" + key + "=" + value;
    run_key += start_key;
    info.config_hash = explore::fnv1a(run_key, explore::fnv1a(config_text));
    writeFileAtomic((out / "coverage.csv").string(), explore::coverageCsv(r));
    writeFileAtomic(
        (out / "trajectory.csv").string(),
        explore::trajectoryCsv(r, explore::sampleStoreys(truth, explorer.floor(), c.robot, r)));
    writeFileAtomic((out / "iterations.csv").string(), explore::iterationsCsv(r));
    writeFileAtomic((out / "phase_times.csv").string(), explore::phaseTimesCsv(r));
    explorer.map().writeBinary((out / "map.bt").string());
    io::writePng((out / "top" / "map.png").string(),
                 explore::mapRaster(truth, explorer.floor(), explorer.map(), c.robot));
    for (std::size_t k = 0; storeys > 1 && k < storeys; ++k) {
      io::writePng(storeyPng("map", k), explore::mapRaster(truth, explorer.floor(), explorer.map(),
                                                           c.robot, static_cast<int>(k)));
    }
    // metrics.json last: its presence says every other file is complete.
    writeFileAtomic((out / "metrics.json").string(), explore::metricsJson(r, info, c));
    if (!o->no_pictures) drawPictures(out.string());

    std::printf("world:        %s (%s), method %s, seed %u\n", truth.name().c_str(),
                file.world.c_str(), method.c_str(), c.seed);
    std::printf("ended:        %s after %.1f s simulated (%zu iterations, %d relocations)\n",
                explore::toString(r.termination), r.sim_time_s, r.iterations.size(),
                r.global_relocations);
    std::printf("coverage:     observed %.2f %%, floor %.2f %%, graph reach %.2f %%, %.1f m^3\n",
                100.0 * r.coverage.observedFraction(), 100.0 * r.coverage.floorFraction(),
                100.0 * r.graph_reach, r.coverage.explored_volume_m3);
    // A world of several storeys: each storey's figures (a single storey's are the totals).
    for (std::size_t k = 0; r.storeys.size() > 1 && k < r.storeys.size(); ++k) {
      const explore::StoreyResult& st = r.storeys[k];
      std::printf(
          "storey %zu:     observed %.2f %%, graph reach %.2f %%, %s (ground %.1f m, %.1f m^2)\n",
          k, 100.0 * st.observed_coverage, 100.0 * st.graph_reach,
          st.visited ? "visited" : "not visited", st.mean_ground_z, st.reachable_m2);
    }
    std::printf("robot:        %.1f m driven, %zu collisions", r.distance_m, r.collisions.size());
    if (!r.scan_hole_refusals.empty()) {
      std::printf(", %zu refusals at holes of the scan", r.scan_hole_refusals.size());
    }
    std::printf("\n");
    std::printf("wall:         %.1f s (%.1fx real time)\n", r.wall_s,
                r.wall_s > 0 ? r.sim_time_s / r.wall_s : 0.0);
    std::printf("wrote:        %s\n", out.string().c_str());
    if (!r.completed) {
      std::fprintf(stderr, "graphgain explore: interrupted; partial results in %s\n",
                   out.string().c_str());
      return 128 + (g_signal.load() != 0 ? g_signal.load() : SIGINT);
    }
    return kExitOk;
  };
}

}  // namespace gg::tools
