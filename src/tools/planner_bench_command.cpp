#include "planner_bench_command.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "commands.h"
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "gg/bench/coverage_logs.h"
#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/config/explore_loader.h"
#include "gg/config/planner_bench_loader.h"
#include "gg/explore/explore_output.h"
#include "gg/planners/problem_benchmark.h"

namespace gg::tools {

namespace fs = std::filesystem;

namespace {

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

int runPlannerBench(const PlannerBenchOptions& o) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  bench::PlannerBenchConfig c = config::loadPlannerBench(o.config);
  for (const std::string& p : o.problems) c.problems.push_back(p);
  if (c.problems.empty()) {
    throw ConfigError(o.config +
                      ": no problems (list folders under `problems:` or give --problems)");
  }
  // The settings of every problem: the explore config it was saved with, found by file hash.
  std::map<std::uint64_t, std::string> configs;
  for (const std::string& e : c.explore_configs) {
    configs.emplace(explore::fnv1a(explore::readFileBytes(e)), e);
  }
  const std::vector<std::string> dirs = config::findPlannerProblems(c.problems);
  // Every problem is read before any runs, so that a broken one fails fast.
  std::vector<bench::PlannerProblem> problems;
  std::map<std::string, std::string> names;
  for (const std::string& d : dirs) {
    problems.push_back(config::loadPlannerProblem(d));
    const bench::PlannerProblem& p = problems.back();
    if (configs.count(p.config_hash) == 0) {
      throw ConfigError(d + "/problem.yaml: saved with explore config '" + p.config_file +
                        "' (hash " + hex(p.config_hash) +
                        "), which none of explore_configs matches byte for byte");
    }
    if (!names.emplace(p.name(), d).second) {
      throw ConfigError(d + ": problem name '" + p.name() + "' is also that of " + names[p.name()] +
                        " (one experiment per name: benchmark them separately)");
    }
  }
  const fs::path out = o.out.empty() ? fs::path("bench_" + c.name) : fs::path(o.out);
  const fs::path log_dir = out / "planner_logs";
  fs::create_directories(log_dir);
  std::printf("planner bench: %s, %zu problems x %zu planners x %d runs, %.3g s per run\n",
              c.name.c_str(), problems.size(), c.planners.size(), c.runs, c.time_limit_s);
  std::fflush(stdout);
  ompl::RNG::setSeed(c.seed);

  std::vector<std::string> logs;
  int ran = 0, skipped = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const bench::PlannerProblem& p = problems[i];
    const fs::path log = log_dir / (p.name() + ".log");
    logs.push_back(log.string());
    if (!o.force && fs::exists(log)) {
      ++skipped;
      std::fprintf(stderr, "graphgain bench: [%zu/%zu] %s: recorded before, skipped\n", i + 1,
                   problems.size(), p.name().c_str());
      continue;
    }
    // The run's --set overrides (a campaign's sweep) apply on top of the file.
    const explore::ExploreConfig ec =
        config::loadExploreFile(configs.at(p.config_hash), p.settings).config;
    map::OccupancyMap map = map::OccupancyMap::fromFile((fs::path(dirs[i]) / p.map_file).string(),
                                                        ec.map, p.frame_origin);
    // FCL prunes its descent on inner nodes: make them those of the leaves that were read.
    map.updateInner();
    if (map.resolution() != p.resolution) {
      throw InputError(dirs[i] + ": " + p.map_file + " has resolution " +
                       std::to_string(map.resolution()) + " m, problem.yaml says " +
                       std::to_string(p.resolution) + " m");
    }
    planners::ProblemBenchmarkInput in;
    in.problem = &p;
    in.map = &map;
    in.classifier = std::make_shared<map::StateClassifier>(map, ec.robot);
    in.local.planner_params = ec.planner_params;
    in.local.gain = ec.gain;
    in.local.hull = ec.hull;
    in.robot_radius = ec.robot.footprintRadius();
    in.bench = c;
    in.version = bench::benchmarkVersion();
    const planners::ProblemBenchmarkResult r = planners::benchmarkProblem(in);
    if (r.planners == 0) {
      std::fprintf(stderr, "graphgain bench: [%zu/%zu] %s: no planner applies, skipped\n", i + 1,
                   problems.size(), p.name().c_str());
      logs.pop_back();
      continue;
    }
    writeFileAtomic(log.string(), r.log);
    ++ran;
    std::fprintf(stderr, "graphgain bench: [%zu/%zu] %s: %d planners x %d runs%s\n", i + 1,
                 problems.size(), p.name().c_str(), r.planners, c.runs,
                 r.skipped.empty() ? "" : " (no viewpoint: stock planners left out)");
  }
  if (logs.empty()) {
    throw InputError("no problem could be benchmarked (none has a planner that applies)");
  }
  const std::string db = (out / "runtime.db").string();
  bench::runBenchmarkStatistics(logs, db, (out / "runtime_db.log").string());
  std::printf("problems:     %d benchmarked now, %d recorded before\n", ran, skipped);
  std::printf("database:     %s (%zu logs in %s)\n", db.c_str(), logs.size(),
              log_dir.string().c_str());
  return kExitOk;
}

}  // namespace gg::tools
