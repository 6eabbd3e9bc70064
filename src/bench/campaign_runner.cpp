#include "gg/bench/campaign_runner.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "gg/bench/spawn_process.h"
#include "gg/common/atomic_file.h"
#include "gg/common/error.h"

namespace gg::bench {

namespace fs = std::filesystem;

std::optional<RunRecord> readRunRecord(const std::string& dir) {
  const fs::path p = fs::path(dir) / "status.yaml";
  if (!fs::exists(p)) return std::nullopt;
  try {
    const YAML::Node n = YAML::LoadFile(p.string());
    RunRecord r;
    const auto status = parseRunStatus(n["status"].as<std::string>());
    if (!status) throw InputError("unknown status");
    r.status = *status;
    r.exit_code = n["exit_code"].as<int>();
    r.signal = n["signal"].as<int>();
    r.wall_s = n["wall_s"].as<double>();
    r.max_rss_mb = n["max_rss_mb"].as<double>();
    return r;
  } catch (const std::exception& e) {
    throw InputError(p.string() + ": corrupt run record (" + e.what() + ")");
  }
}

void writeRunRecord(const std::string& dir, const RunRecord& r) {
  const fs::path p = fs::path(dir) / "status.yaml";
  writeStreamAtomic(p.string(), [&](std::ostream& out) {
    out << "status: " << toString(r.status) << "\n"
        << "exit_code: " << r.exit_code << "\n"
        << "signal: " << r.signal << "\n"
        << "wall_s: " << formatReal(r.wall_s) << "\n"
        << "max_rss_mb: " << formatReal(r.max_rss_mb) << "\n";
  });
}

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  std::size_t run = 0;
  std::string dir;
  Clock::time_point start;
  bool timed_out = false;
  bool killed = false;
  Clock::time_point term_sent;
};

// An exploration that ended by itself: explored out counts as the exact solution.
RunStatus statusOfFinishedRun(const std::string& dir) {
  try {
    const YAML::Node m = YAML::LoadFile((fs::path(dir) / "metrics.json").string());
    const std::string why = m["termination_reason"].as<std::string>();
    if (!m["completed"].as<bool>()) return RunStatus::kAbort;
    if (why == "no_candidates" || why == "returned_home") return RunStatus::kExact;
    return RunStatus::kApproximate;
  } catch (const std::exception&) {
    return RunStatus::kCrash;  // exit 0 without readable metrics
  }
}

pid_t spawnExplore(const std::string& exe, const Campaign& c, const CampaignRun& r,
                   const std::string& dir) {
  std::vector<std::string> args{exe,      "explore", "--config",     r.config,
                                "--gain", r.method,  "--seed",       std::to_string(r.seed),
                                "--out",  dir,       "--no-pictures"};
  if (c.shadow_gain) args.push_back("--shadow-gain");
  for (const auto& [key, value] : r.settings) {
    args.push_back("--set");
    args.push_back(key + "=" + value);
  }
  if (!c.save_snapshots.empty()) {
    args.push_back("--save-snapshots");
    args.push_back(c.save_snapshots);
  }
  if (c.max_sim_time_s) {
    args.push_back("--max-sim-time");
    args.push_back(formatReal(*c.max_sim_time_s));
  }
  const pid_t pid = spawnProcess(std::move(args), (fs::path(dir) / "explore.log").string());
  if (pid < 0) throw InputError("cannot start '" + exe + "' for run " + r.id());
  return pid;
}

}  // namespace

CampaignRunner::CampaignRunner(Campaign campaign, std::string out_dir, std::string executable)
    : campaign_(std::move(campaign)), out_(std::move(out_dir)), exe_(std::move(executable)) {}

CampaignSummary CampaignRunner::run(int jobs, const Shard& shard, const std::atomic<int>& stop,
                                    const std::function<void(const std::string&)>& progress) {
  CampaignSummary sum;
  const std::vector<CampaignRun> runs = campaign_.runs();
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (!shard.owns(k)) continue;
    ++sum.owned;
    const std::string dir = (fs::path(out_) / "runs" / runs[k].id()).string();
    if (readRunRecord(dir)) {
      ++sum.skipped;
    } else {
      todo.push_back(k);
    }
  }
  const auto timeout = std::chrono::duration<double>(campaign_.timeout_s);
  std::map<pid_t, Child> children;
  std::size_t next = 0;
  int done = sum.skipped;
  bool forwarded = false;
  while (next < todo.size() || !children.empty()) {
    while (stop.load() == 0 && next < todo.size() && static_cast<int>(children.size()) < jobs) {
      Child c;
      c.run = todo[next++];
      c.dir = (fs::path(out_) / "runs" / runs[c.run].id()).string();
      fs::create_directories(c.dir);
      c.start = Clock::now();
      c.pid = spawnExplore(exe_, campaign_, runs[c.run], c.dir);
      children[c.pid] = c;
    }
    if (stop.load() != 0 && !forwarded) {
      // A stop signal that reached only this process (e.g. SIGTERM from a scheduler) is passed
      // on, so that the running explorations write their partial data and end.
      forwarded = true;
      for (const auto& [p, c] : children) kill(p, SIGINT);
    }
    if (stop.load() != 0 && next < todo.size()) {
      next = todo.size();  // launch nothing more
      sum.interrupted = true;
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid <= 0) {
      const auto now = Clock::now();
      for (auto& [p, c] : children) {
        // The wall-clock limit: SIGTERM lets the run write its partial results, SIGKILL
        // follows if it does not end within 10 s.
        if (!c.timed_out && now - c.start > timeout) {
          c.timed_out = true;
          c.term_sent = now;
          kill(p, SIGTERM);
        } else if (c.timed_out && !c.killed && now - c.term_sent > std::chrono::seconds(10)) {
          c.killed = true;
          kill(p, SIGKILL);
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = children.find(pid);
    if (it == children.end()) continue;
    const Child c = it->second;
    children.erase(it);
    RunRecord r;
    r.wall_s = std::chrono::duration<double>(Clock::now() - c.start).count();
    r.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    if (c.timed_out) {
      r.status = RunStatus::kTimeout;
    } else if (stop.load() != 0 && (r.exit_code >= 128 || r.signal != 0)) {
      r.status = RunStatus::kAbort;
    } else if (r.signal != 0) {
      r.status = RunStatus::kCrash;
    } else if (r.exit_code == 0) {
      r.status = statusOfFinishedRun(c.dir);
    } else if (r.exit_code == 2) {
      r.status = RunStatus::kInvalidStart;
    } else {
      r.status = RunStatus::kCrash;
    }
    if (r.status == RunStatus::kAbort) {
      sum.interrupted = true;
      continue;  // not recorded: it runs again when the campaign resumes
    }
    writeRunRecord(c.dir, r);
    ++sum.ran;
    ++done;
    if (r.status != RunStatus::kExact && r.status != RunStatus::kApproximate) {
      ++sum.failed;
    }
    if (progress) {
      char line[256];
      std::snprintf(line, sizeof line, "[%d/%d] %s: %s (%.1f s)", done, sum.owned,
                    runs[c.run].id().c_str(), toString(r.status), r.wall_s);
      progress(line);
    }
  }
  if (stop.load() != 0) sum.interrupted = true;
  return sum;
}

}  // namespace gg::bench
