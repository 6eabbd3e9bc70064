#ifndef GG_BENCH_BENCHMARK_LOG_H_
#define GG_BENCH_BENCHMARK_LOG_H_

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace gg::bench {

/// A run's outcome, numbered as OMPL 1.5.2's `ompl::base::PlannerStatus::StatusType`, so that
/// the `status ENUM` column of a benchmark database means the same as for OMPL's planners.
/// An exploration maps onto it as: explored out (no candidate left, or returned home) = exact
/// solution; ended by a cap or a stall = approximate solution; the wall-clock limit = timeout;
/// killed by a signal or an unexpected exit code = crash; the explore command refused its input
/// = invalid start; stopped by the user = abort.
enum class RunStatus {
  kUnknown = 0,
  kInvalidStart = 1,
  kInvalidGoal = 2,
  kUnrecognizedGoal = 3,
  kTimeout = 4,
  kApproximate = 5,
  kExact = 6,
  kCrash = 7,
  kAbort = 8,
};

/// Short name used in status files: unknown, invalid_start, ..., exact, crash, abort.
const char* toString(RunStatus s);
/// Inverse of toString(); nullopt for an unknown name.
std::optional<RunStatus> parseRunStatus(const std::string& name);

/// One run: values keyed by "<name> <TYPE>" (OMPL's property keys, e.g. "time REAL"), and
/// progress samples keyed the same way (each sample has "time REAL").
struct LogRun {
  std::map<std::string, std::string> values;
  std::vector<std::map<std::string, std::string>> progress;
};

/// One planner configuration of an experiment (a method, for exploration campaigns).
struct LogPlanner {
  std::string name;                           ///< Written as is (e.g. "geometric_GraphGain").
  std::map<std::string, std::string> common;  ///< Settings, written as "<key> = <value>".
  bool has_progress = false;                  ///< Writes the progress section (even if empty).
  std::vector<LogRun> runs;
};

/// One experiment: what `ompl::tools::Benchmark::saveResultsToStream` writes.
struct LogExperiment {
  std::string name;                               ///< No whitespace (the stats script).
  std::map<std::string, std::string> parameters;  ///< "<name> <TYPE>" -> value.
  std::string host = "UNKNOWN";
  std::string date;     ///< "YYYY-MM-DD HH:MM:SS".
  std::string setup;    ///< Free text (multi-line allowed).
  std::string cpuinfo;  ///< Free text (multi-line allowed).
  std::uint64_t seed = 0;
  double max_time_s = 0.0;
  double max_mem_mb = 0.0;
  int run_count = 0;
  double total_time_s = 0.0;
  std::vector<LogPlanner> planners;
};

/// Writes `e` in OMPL 1.5.2's benchmark log format (doc/markdown/benchmark.md; the order and
/// punctuation of saveResultsToStream), with `version` on the first line after "OMPL version "
/// (Debian's OMPL reports an empty version). Run property columns are the sorted union of every
/// run's keys, a missing key leaving an empty value (SQL NULL).
/// @throws gg::ConfigError for a name with whitespace, a key without a type, or a value that the
///         format cannot carry ("; " in run values, ',' or ';' in progress values, newlines).
void writeBenchmarkLog(std::ostream& out, const std::string& version, const LogExperiment& e);

/// A double as the log carries it: up to 10 significant digits; NaN and infinities as "nan"
/// and "inf" (SQL NULL in the database).
std::string formatReal(double v);

}  // namespace gg::bench

#endif  // GG_BENCH_BENCHMARK_LOG_H_
