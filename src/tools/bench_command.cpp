// `graphgain bench explore|merge|planner`: exploration campaigns and planner problems as OMPL
// benchmark logs and Planner Arena databases.
#include <atomic>
#include <climits>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "commands.h"
#include "planner_bench_command.h"
#include <unistd.h>

#include "gg/bench/campaign_runner.h"
#include "gg/bench/coverage_logs.h"
#include "gg/common/error.h"
#include "gg/config/campaign_loader.h"

namespace gg::tools {

namespace fs = std::filesystem;

namespace {

std::atomic<int> g_bench_stop{0};

void onBenchSignal(int sig) { g_bench_stop = sig; }

std::string selfExecutable() {
  char buf[PATH_MAX] = {0};
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw InputError("cannot find the graphgain executable (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

// Logs and database of everything recorded under `roots`, with a line per missing run.
int writeDatabase(const bench::Campaign& c, const std::vector<std::string>& roots,
                  const std::string& out, bool missing_is_error) {
  const bench::CoverageLogs logs = bench::buildCoverageLogs(c, roots);
  bench::writeCoverageDatabase(logs, out);
  std::size_t recorded = 0;
  for (const auto& e : logs.experiments) {
    for (const auto& p : e.planners) recorded += p.runs.size();
  }
  std::printf("database:     %s (%zu runs, %zu logs in %s)\n",
              (fs::path(out) / "coverage.db").string().c_str(), recorded, logs.experiments.size(),
              (fs::path(out) / "logs").string().c_str());
  if (!logs.missing.empty()) {
    std::fprintf(stderr, "graphgain bench: %zu runs not recorded yet:", logs.missing.size());
    for (const std::string& id : logs.missing) std::fprintf(stderr, " %s", id.c_str());
    std::fprintf(stderr, "\n");
    if (missing_is_error) return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmark campaigns: OMPL benchmark logs and Planner Arena databases");
  bench->require_subcommand(1);

  struct Options {
    std::string campaign, out, shard = "1/1";
    int jobs = 1;
    std::vector<std::string> from;
    bool allow_missing = false;
  };
  auto o = std::make_shared<Options>();

  CLI::App* run = bench->add_subcommand(
      "explore",
      "Run an exploration campaign (worlds x methods x seeds), one graphgain explore process per "
      "run, resumable; write logs/<world>.log and coverage.db");
  run->add_option("--campaign", o->campaign, "Campaign YAML (configs/campaigns/)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", o->out, "Campaign directory (default: bench_<campaign name>)");
  run->add_option("--jobs,-j", o->jobs, "Runs at a time (a process pool)")
      ->check(CLI::Range(1, 256));
  run->add_option("--shard", o->shard,
                  "Run only shard i of N (i/N, e.g. a Slurm array task); merge afterwards");

  CLI::App* merge = bench->add_subcommand(
      "merge", "Join the runs of campaign directories (e.g. shards) into one coverage.db");
  merge->add_option("--campaign", o->campaign, "Campaign YAML")
      ->required()
      ->check(CLI::ExistingFile);
  merge->add_option("--out", o->out, "Directory of the merged logs and database")->required();
  merge->add_option("--from", o->from, "Campaign directories to read runs from (default: --out)")
      ->check(CLI::ExistingDirectory);
  merge->add_flag("--allow-missing", o->allow_missing,
                  "Write the database even when runs are not recorded yet");

  auto po = std::make_shared<PlannerBenchOptions>();
  CLI::App* planner = bench->add_subcommand(
      "planner",
      "Run saved planning problems (graphgain explore --save-snapshots) through OMPL's "
      "Benchmark: ExplorationRRG with Graph and Unknown Gain, RRT, RRTConnect, PRM; write "
      "planner_logs/ and runtime.db");
  planner->add_option("--config", po->config, "Planner benchmark YAML (configs/bench/)")
      ->required()
      ->check(CLI::ExistingFile);
  planner->add_option("--out", po->out, "Output directory (default: bench_<name>)");
  planner
      ->add_option("--problems", po->problems,
                   "Problem folders, or folders holding them (added to the config's)")
      ->check(CLI::ExistingDirectory);
  planner->add_flag("--force", po->force, "Re-run problems that already have a log");

  return [o, po, merge, planner]() -> int {
    if (planner->parsed()) return runPlannerBench(*po);
    const bench::Campaign c = config::loadCampaign(o->campaign);
    if (o->out.empty()) o->out = "bench_" + c.name;
    if (merge->parsed()) {
      std::vector<std::string> roots = o->from;
      if (roots.empty()) roots.push_back(o->out);
      fs::create_directories(o->out);
      return writeDatabase(c, roots, o->out, !o->allow_missing);
    }
    const bench::Shard shard = bench::Shard::parse(o->shard);
    fs::create_directories(o->out);
    std::printf(
        "campaign:     %s, %zu runs (%zu worlds x %zu methods x %zu seeds), shard %d/%d, "
        "%d jobs\n",
        c.name.c_str(), c.runs().size(), c.configs.size(), c.methods.size(), c.seeds.size(),
        shard.index, shard.count, o->jobs);
    std::fflush(stdout);
    bench::CampaignRunner runner(c, o->out, selfExecutable());
    g_bench_stop = 0;
    auto old_int = std::signal(SIGINT, onBenchSignal);
    auto old_term = std::signal(SIGTERM, onBenchSignal);
    const bench::CampaignSummary s = runner.run(
        o->jobs, shard, g_bench_stop,
        [](const std::string& l) { std::fprintf(stderr, "graphgain bench: %s\n", l.c_str()); });
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    std::printf("runs:         %d of shard %d/%d: %d recorded before, %d now (%d failed)\n",
                s.owned, shard.index, shard.count, s.skipped, s.ran, s.failed);
    // Shards of a job array may share one directory: only the merge writes logs and database.
    int rc = kExitOk;
    if (shard.count > 1) {
      std::printf(
          "database:     not written by a shard; when every shard is done run\n"
          "              graphgain bench merge --campaign %s --out DIR --from DIRS...\n",
          o->campaign.c_str());
    } else {
      rc = writeDatabase(c, {o->out}, o->out, /*missing_is_error=*/false);
    }
    if (s.interrupted) {
      std::fprintf(stderr,
                   "graphgain bench: interrupted; finished runs are kept, run the same command "
                   "again to resume\n");
      return 128 + (g_bench_stop.load() != 0 ? g_bench_stop.load() : SIGINT);
    }
    return rc;
  };
}

}  // namespace gg::tools
