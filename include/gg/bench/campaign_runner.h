#ifndef GG_BENCH_CAMPAIGN_RUNNER_H_
#define GG_BENCH_CAMPAIGN_RUNNER_H_

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "gg/bench/benchmark_log.h"
#include "gg/bench/campaign.h"

namespace gg::bench {

/// How one run of a campaign ended (`status.yaml` in its directory, written when it ended).
struct RunRecord {
  RunStatus status = RunStatus::kUnknown;
  int exit_code = -1;   ///< The process's exit status (-1: killed by a signal).
  int signal = 0;       ///< The signal that ended it, 0 if none.
  double wall_s = 0.0;  ///< Wall-clock time of the process.
  double max_rss_mb = 0.0;
};

/// Reads `<dir>/status.yaml`; nullopt when absent. @throws InputError when it is corrupt.
std::optional<RunRecord> readRunRecord(const std::string& dir);
/// Writes `<dir>/status.yaml` (temporary name + rename).
void writeRunRecord(const std::string& dir, const RunRecord& r);

/// What CampaignRunner::run() did.
struct CampaignSummary {
  int owned = 0;    ///< Runs of the shard.
  int skipped = 0;  ///< Already recorded by an earlier invocation (resumed).
  int ran = 0;      ///< Ran and recorded now.
  int failed = 0;   ///< Of those: timeout, crash or invalid start.
  bool interrupted = false;
};

/// Runs a campaign's explorations as separate `graphgain explore` processes, `jobs` at a time
/// (a process pool), each in `<out>/runs/<world>/<method>_s<seed>/` with its output in
/// `explore.log`. A crash or a timeout loses only that run and is recorded with its status;
/// runs that already have a record are skipped, so an interrupted or sharded campaign resumes
/// where it stopped. A run that the stop flag interrupted is not recorded (it runs again next
/// time).
class CampaignRunner {
 public:
  /// @param[in] executable the graphgain binary that runs `explore`.
  CampaignRunner(Campaign campaign, std::string out_dir, std::string executable);

  /// Runs the shard's unrecorded runs. `progress` receives one line per finished run.
  CampaignSummary run(int jobs, const Shard& shard, const std::atomic<int>& stop,
                      const std::function<void(const std::string&)>& progress);

 private:
  Campaign campaign_;
  std::string out_;
  std::string exe_;
};

}  // namespace gg::bench

#endif  // GG_BENCH_CAMPAIGN_RUNNER_H_
