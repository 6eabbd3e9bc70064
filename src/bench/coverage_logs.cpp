#include "gg/bench/coverage_logs.h"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "gg/bench/campaign_runner.h"
#include "gg/bench/spawn_process.h"
#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/config/explore_loader.h"

namespace gg::bench {

namespace fs = std::filesystem;

namespace {

std::string plannerName(const std::string& method) {
  return method == "graph" ? "geometric_GraphGain" : "geometric_UnknownGain";
}

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return "UNKNOWN";
  std::string h(buf);
  for (char& ch : h) {
    if (ch == ' ' || ch == '\t') ch = '_';
  }
  return h;
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model;
  int cores = 0;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  return model.empty() ? "unknown" : model + " (" + std::to_string(cores) + " logical cores)";
}

// The value of one metrics.json node as the log's text for a column of `type` (BOOLEAN, INTEGER,
// REAL or TEXT); null or absent: the empty value, SQL NULL.
std::string columnValue(const YAML::Node& n, const std::string& type) {
  if (!n || n.IsNull()) return "";
  if (type == "BOOLEAN") return n.as<bool>() ? "1" : "0";
  if (type == "INTEGER") return std::to_string(n.as<long long>());
  if (type == "REAL") return formatReal(n.as<double>());
  return n.as<std::string>();
}

// The node at a dotted path of `node`; a null node when a part is missing. (Walking with one
// Node variable would not do: assigning a yaml-cpp node overwrites the node it refers to.)
YAML::Node atPath(const YAML::Node& node, const std::string& path) {
  const std::size_t dot = path.find('.');
  const std::string head = path.substr(0, dot);
  if (!node.IsMap() || !node[head]) return YAML::Node();
  const YAML::Node child = node[head];
  return dot == std::string::npos ? child : atPath(child, path.substr(dot + 1));
}

// Every metric column is written, empty (SQL NULL) for a run that left no metrics.json (a crash,
// or a timeout that killed it before it could write one), so that the database's columns do not
// depend on how its runs ended.
void addMetrics(const std::string& dir, LogRun& run) {
  const fs::path p = fs::path(dir) / "metrics.json";
  try {
    const YAML::Node m = fs::exists(p) ? YAML::LoadFile(p.string()) : YAML::Node();
    for (const MetricColumn& c : metricColumns()) {
      const YAML::Node n = atPath(m, c.path);
      const std::string column = c.column;
      run.values[column] = columnValue(n, column.substr(column.rfind(' ') + 1));
    }
  } catch (const std::exception& e) {
    throw InputError(p.string() + ": corrupt metrics (" + e.what() + ")");
  }
}

void addProgress(const std::string& dir, double period, LogRun& run) {
  std::ifstream in(fs::path(dir) / "coverage.csv");
  if (!in) return;
  std::string line;
  // Header: t_s,observed,floor,explored_volume_m3,distance_m[,graph_reach]; a run written before
  // graph reach was sampled has no sixth column, and its graph reach is SQL NULL. A world of
  // several storeys adds per-storey columns (observed_storey_<k>, graph_reach_storey_<k>), each a
  // progress property of its own (ompl_benchmark_statistics adds the columns it meets).
  std::getline(in, line);
  std::vector<std::string> extra;
  {
    std::istringstream header(line);
    std::string name;
    for (int k = 0; std::getline(header, name, ','); ++k) {
      if (k >= 6) extra.push_back(name + " REAL");
    }
  }
  double next = 0.0;
  std::map<std::string, std::string> last;
  bool last_taken = true;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, observed, floor, volume, distance, reach;
    if (!std::getline(row, t, ',') || !std::getline(row, observed, ',') ||
        !std::getline(row, floor, ',') || !std::getline(row, volume, ',') ||
        !std::getline(row, distance, ',')) {
      throw InputError((fs::path(dir) / "coverage.csv").string() + ": malformed row '" + line +
                       "'");
    }
    std::getline(row, reach, ',');
    char* end = nullptr;
    const double t_s = std::strtod(t.c_str(), &end);
    if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(t_s)) {
      throw InputError((fs::path(dir) / "coverage.csv").string() + ": time '" + t +
                       "' is not a number");
    }
    last = {{"time REAL", t},
            {"observed_coverage REAL", observed},
            {"explored_volume REAL", volume},
            {"distance REAL", distance},
            {"graph_reach REAL", reach}};
    std::string field;
    for (std::size_t k = 0; k < extra.size() && std::getline(row, field, ','); ++k) {
      last[extra[k]] = field;
    }
    last_taken = t_s + 1e-9 >= next;
    if (!last_taken) continue;
    next = t_s + period;
    run.progress.push_back(last);
  }
  // The run's final state is always a sample, whatever the period.
  if (!last_taken) run.progress.push_back(last);
}

// Whether every value of the sweep axis `key` is a number (a REAL parameter; else TEXT).
bool sweepIsNumeric(const Campaign& c, const std::string& key) {
  for (const SweepAxis& a : c.sweep) {
    if (a.key != key) continue;
    for (const std::string& v : a.values) {
      char* end = nullptr;
      std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size()) return false;
    }
  }
  return true;
}

}  // namespace

const std::vector<MetricColumn>& metricColumns() {
  // docs/metrics.schema.json's "x-db" annotations, in the schema's order (a unit test compares
  // the two). The deciding gain's hull + gain on the final tree of each iteration and the other
  // gain's on the same tree (--shadow-gain) give the paper's per-iteration gain-time ratio.
  static const std::vector<MetricColumn> columns = {
      {"completed", "completed BOOLEAN"},
      {"termination_reason", "termination_reason TEXT"},
      {"sim_time_s", "sim_time REAL"},
      {"time_to_95_s", "time_to_95 REAL"},
      {"time_to_99_s", "time_to_99 REAL"},
      {"distance_m", "distance REAL"},
      {"observed_coverage", "observed_coverage REAL"},
      {"floor_coverage", "floor_coverage REAL"},
      {"graph_reach", "graph_reach REAL"},
      {"graph_reach_time_to_95_s", "reach_time_to_95 REAL"},
      {"graph_reach_time_to_99_s", "reach_time_to_99 REAL"},
      {"explored_volume_m3", "explored_volume REAL"},
      {"collisions", "collisions INTEGER"},
      {"scan_hole_refusals", "scan_hole_refusals INTEGER"},
      {"iterations", "iterations INTEGER"},
      {"global_relocations", "global_relocations INTEGER"},
      {"watchdog_relocations", "watchdog_relocations INTEGER"},
      {"gainless_relocations", "gainless_relocations INTEGER"},
      {"reach_plans", "reach_plans INTEGER"},
      {"reach_plans_found", "reach_plans_found INTEGER"},
      {"wall.sim_speed", "sim_speed REAL"},
      {"wall.scan_ms.mean", "scan_time REAL"},
      {"wall.tree_ms.mean", "tree_time REAL"},
      {"wall.final_gain_ms.mean", "gain_time REAL"},
      {"wall.shadow_gain_ms.mean", "shadow_gain_time REAL"},
  };
  return columns;
}

std::string benchmarkVersion() {
  return std::string("graphgain-") + GG_VERSION + "_ompl-" + GG_OMPL_VERSION;
}

CoverageLogs buildCoverageLogs(const Campaign& campaign, const std::vector<std::string>& roots) {
  CoverageLogs out;
  const std::vector<CampaignRun> runs = campaign.runs();
  for (const CampaignExperiment& x : campaign.experiments()) {
    const std::string& config = campaign.configs[x.config];
    const config::ExploreFile f = config::loadExploreFile(config, x.settings);
    LogExperiment e;
    e.name = x.name;
    // The sweep's values: Planner Arena's problem parameters (columns after the fixed ones).
    for (const auto& [key, value] : x.settings) {
      std::string name = key;
      for (char& ch : name) {
        if (ch == '.' || ch == '-') ch = '_';
      }
      e.parameters[name + (sweepIsNumeric(campaign, key) ? " REAL" : " TEXT")] = value;
    }
    const double sim_cap = campaign.max_sim_time_s.value_or(f.config.loop.max_sim_time_s);
    e.parameters["map_resolution REAL"] = formatReal(f.config.map.resolution);
    e.parameters["window_half_x REAL"] = formatReal(f.config.gain.window_half_extent_m.x());
    e.parameters["robot_radius REAL"] = formatReal(f.config.robot.footprintRadius());
    e.parameters["sensor_range REAL"] = formatReal(f.config.sensor.max_range);
    e.parameters["max_speed REAL"] = formatReal(f.config.loop.max_speed_mps);
    e.parameters["max_sim_time REAL"] = formatReal(sim_cap);
    e.host = hostName();
    e.date = nowUtc();
    e.setup = "graphgain exploration campaign '" + campaign.name + "'\nconfig: " + config +
              "\nworld: " + f.world + "\n";
    for (const auto& [key, value] : x.settings) e.setup += "set: " + key + "=" + value + "\n";
    e.cpuinfo = cpuInfo();
    e.max_time_s = campaign.timeout_s;
    e.max_mem_mb = 0.0;
    e.run_count = static_cast<int>(campaign.seeds.size());
    for (const std::string& method : campaign.methods) {
      LogPlanner p;
      p.name = plannerName(method);
      p.common["gain.method"] = method;
      p.common["campaign"] = campaign.name;
      p.common["shadow_gain"] = campaign.shadow_gain ? "1" : "0";
      p.has_progress = true;
      for (const CampaignRun& r : runs) {
        if (r.world != x.name || r.method != method) continue;
        std::optional<RunRecord> rec;
        std::string dir;
        for (const std::string& root : roots) {
          dir = (fs::path(root) / "runs" / r.id()).string();
          rec = readRunRecord(dir);
          if (rec) break;
        }
        if (!rec) {
          out.missing.push_back(r.id());
          continue;
        }
        LogRun run;
        run.values["status ENUM"] = std::to_string(static_cast<int>(rec->status));
        run.values["solved BOOLEAN"] = rec->status == RunStatus::kExact ? "1" : "0";
        run.values["time REAL"] = formatReal(rec->wall_s);
        run.values["memory REAL"] = formatReal(rec->max_rss_mb);
        run.values["seed INTEGER"] = std::to_string(r.seed);
        addMetrics(dir, run);
        addProgress(dir, campaign.progress_period_s, run);
        e.total_time_s += rec->wall_s;
        p.runs.push_back(std::move(run));
      }
      e.planners.push_back(std::move(p));
    }
    out.experiments.push_back(std::move(e));
  }
  return out;
}

void writeCoverageDatabase(const CoverageLogs& logs, const std::string& out) {
  const fs::path dir = fs::path(out) / "logs";
  fs::create_directories(dir);
  std::vector<std::string> files;
  for (const LogExperiment& e : logs.experiments) {
    const fs::path p = dir / (e.name + ".log");
    writeStreamAtomic(p.string(),
                      [&](std::ostream& f) { writeBenchmarkLog(f, benchmarkVersion(), e); });
    files.push_back(p.string());
  }
  runBenchmarkStatistics(files, (fs::path(out) / "coverage.db").string(),
                         (fs::path(out) / "coverage_db.log").string());
}

void runBenchmarkStatistics(const std::vector<std::string>& logs, const std::string& db,
                            const std::string& script_log) {
  const std::string script = "/usr/bin/ompl_benchmark_statistics";
  if (!fs::exists(script)) {
    throw InputError(script +
                     " not found (Debian package ompl-demos; scripts/setup installs it); the logs "
                     "are kept");
  }
  // The database is written under a temporary name and renamed only when the script succeeded,
  // so a failed run never leaves a database that looks complete.
  bool ok = false;
  try {
    commitFileAtomic(db, [&](const std::string& tmp_db) {
      fs::remove(tmp_db);
      // Debian's interpreter: the script's own shebang, whatever python3 comes first on PATH.
      std::vector<std::string> args{"/usr/bin/python3", script, "-d", tmp_db};
      args.insert(args.end(), logs.begin(), logs.end());
      const pid_t pid = spawnProcess(std::move(args), script_log);
      int status = -1;
      if (pid > 0) waitpid(pid, &status, 0);
      ok = pid > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(tmp_db);
      return ok;
    });
  } catch (const InputError&) {
    if (ok) throw;  // The script succeeded; the rename failed and the error says why.
    throw InputError("ompl_benchmark_statistics failed (see " + script_log +
                     "); the logs are kept");
  }
}

}  // namespace gg::bench
