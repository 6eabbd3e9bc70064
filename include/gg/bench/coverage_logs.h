#ifndef GG_BENCH_COVERAGE_LOGS_H_
#define GG_BENCH_COVERAGE_LOGS_H_

#include <string>
#include <vector>

#include "gg/bench/benchmark_log.h"
#include "gg/bench/campaign.h"

namespace gg::bench {

/// The coverage benchmark of a campaign in OMPL's log form: one experiment per world, one
/// planner per method, one run per seed.
struct CoverageLogs {
  std::vector<LogExperiment> experiments;
  std::vector<std::string> missing;  ///< Run ids without a record in any root.
};

/// One figure of a run's metrics.json that becomes a run column of coverage.db.
struct MetricColumn {
  const char* path;    ///< Dotted path in metrics.json, e.g. "wall.final_gain_ms.mean".
  const char* column;  ///< The log's column with its type, e.g. "gain_time REAL".
};

/// The metrics.json figures that coverage.db holds per run: the "x-db" annotations of
/// docs/metrics.schema.json, the one definition of metrics.json (a unit test checks both ways).
const std::vector<MetricColumn>& metricColumns();

/// Collects the recorded runs of `campaign` from the campaign directories `roots` (each with a
/// `runs/` tree; the first root holding a run's record wins, so shard outputs merge). Run
/// properties are the run's status, wall time and memory, and the figures of its metrics.json
/// (absent for a run that left none, e.g. a crash: SQL NULL); progress properties are observed
/// coverage, explored volume, distance and graph reach over simulated time (the `time` column),
/// every campaign.progress_period_s. Wall-clock figures are the `time`, `memory`, `sim_speed` and
/// `*_time` (ms per iteration) columns; everything else is deterministic.
/// @throws InputError for a corrupt record or metrics file.
CoverageLogs buildCoverageLogs(const Campaign& campaign, const std::vector<std::string>& roots);

/// Writes `<out>/logs/<world>.log` for every experiment (temporary name + rename) and builds
/// `<out>/coverage.db` from them with Debian's `ompl_benchmark_statistics` (ompl-demos) into a
/// temporary file renamed on success. @throws InputError when the script is missing or fails
/// (the logs are kept).
void writeCoverageDatabase(const CoverageLogs& logs, const std::string& out);

/// Builds the database `db` from OMPL benchmark logs with Debian's `ompl_benchmark_statistics`
/// (ompl-demos, run by /usr/bin/python3), through a temporary file renamed on success; the
/// script's output goes to `script_log`. @throws InputError when the script is missing or fails.
void runBenchmarkStatistics(const std::vector<std::string>& logs, const std::string& db,
                            const std::string& script_log);

/// The first line's version: graphgain's and the OMPL package's, one word.
std::string benchmarkVersion();

}  // namespace gg::bench

#endif  // GG_BENCH_COVERAGE_LOGS_H_
