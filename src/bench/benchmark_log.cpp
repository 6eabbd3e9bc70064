#include "gg/bench/benchmark_log.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "gg/common/error.h"

namespace gg::bench {

namespace {

constexpr const char* kStatusNames[] = {
    "unknown", "invalid_start", "invalid_goal", "unrecognized_goal", "timeout", "approximate",
    "exact",   "crash",         "abort"};

// The descriptions of OMPL 1.5.2's status enum line (PlannerStatus::asString; ABORT has no
// case there and prints "Unknown status").
constexpr const char* kStatusLine =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
    "Approximate solution|Exact solution|Crash|Unknown status";

bool hasWhitespace(const std::string& s) { return s.find_first_of(" \t\r\n") != std::string::npos; }

// "<name words> <TYPE>": at least two words, the type a plain upper-case word.
void checkKey(const std::string& key, const std::string& where) {
  const std::size_t space = key.rfind(' ');
  if (key.empty() || space == std::string::npos || space == 0 || space + 1 == key.size() ||
      key.find_first_of("\t\r\n;,=") != std::string::npos) {
    throw ConfigError(where + ": property key '" + key + "' is not '<name> <TYPE>'");
  }
  for (std::size_t i = space + 1; i < key.size(); ++i) {
    if (key[i] < 'A' || key[i] > 'Z') {
      throw ConfigError(where + ": property key '" + key + "' has no upper-case type");
    }
  }
}

void checkValue(const std::string& value, const char* forbidden, const std::string& where) {
  if (value.find_first_of("\r\n") != std::string::npos ||
      (forbidden != nullptr && value.find(forbidden) != std::string::npos)) {
    throw ConfigError(where + ": value '" + value + "' cannot be carried by the log format");
  }
}

void checkProgressValue(const std::string& value, const std::string& where) {
  if (value.find_first_of(",;\r\n") != std::string::npos) {
    throw ConfigError(where + ": progress value '" + value + "' contains ',' or ';'");
  }
}

// Text framed by <<<| and |>>> must not close the frame early.
void writeMultiline(std::ostream& out, const std::string& text) {
  out << "<<<|\n";
  std::string body = text;
  if (!body.empty() && body.back() != '\n') body += '\n';
  std::size_t pos = 0;
  while ((pos = body.find("|>>>", pos)) != std::string::npos) body.replace(pos, 4, "| >>>");
  out << body << "|>>>\n";
}

}  // namespace

const char* toString(RunStatus s) { return kStatusNames[static_cast<int>(s)]; }

std::optional<RunStatus> parseRunStatus(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(RunStatus::kAbort); ++i) {
    if (name == kStatusNames[i]) return static_cast<RunStatus>(i);
  }
  return std::nullopt;
}

std::string formatReal(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void writeBenchmarkLog(std::ostream& out, const std::string& version, const LogExperiment& e) {
  const std::string where = "benchmark log '" + e.name + "'";
  if (e.name.empty() || hasWhitespace(e.name)) {
    throw ConfigError(where + ": the experiment name must be one word");
  }
  checkValue(version, nullptr, where);
  checkValue(e.host, nullptr, where);
  if (hasWhitespace(e.host)) throw ConfigError(where + ": the host name must be one word");
  out << "OMPL version " << version << "\n";
  out << "Experiment " << e.name << "\n";
  out << e.parameters.size() << " experiment properties\n";
  for (const auto& [key, value] : e.parameters) {
    checkKey(key, where);
    checkValue(value, " = ", where);
    out << key << " = " << value << "\n";
  }
  out << "Running on " << e.host << "\n";
  out << "Starting at " << e.date << "\n";
  writeMultiline(out, e.setup);
  writeMultiline(out, e.cpuinfo);
  out << e.seed << " is the random seed\n";
  out << formatReal(e.max_time_s) << " seconds per run\n";
  out << formatReal(e.max_mem_mb) << " MB per run\n";
  out << e.run_count << " runs per planner\n";
  out << formatReal(e.total_time_s) << " seconds spent to collect the data\n";
  out << "1 enum type\n" << kStatusLine << "\n";
  out << e.planners.size() << " planners\n";
  for (const LogPlanner& p : e.planners) {
    const std::string pw = where + " planner '" + p.name + "'";
    if (p.name.empty() || hasWhitespace(p.name)) {
      throw ConfigError(pw + ": the planner name must be one word");
    }
    out << p.name << "\n";
    out << p.common.size() << " common properties\n";
    for (const auto& [key, value] : p.common) {
      checkValue(key, " = ", pw);
      checkValue(value, nullptr, pw);
      out << key << " = " << value << "\n";
    }
    std::set<std::string> keys;
    for (const LogRun& r : p.runs) {
      for (const auto& kv : r.values) keys.insert(kv.first);
    }
    out << keys.size() << " properties for each run\n";
    for (const std::string& k : keys) {
      checkKey(k, pw);
      out << k << "\n";
    }
    out << p.runs.size() << " runs\n";
    for (const LogRun& r : p.runs) {
      for (const std::string& k : keys) {
        const auto it = r.values.find(k);
        if (it != r.values.end()) checkValue(it->second, "; ", pw);
        out << (it != r.values.end() ? it->second : std::string()) << "; ";
      }
      out << "\n";
    }
    if (p.has_progress) {
      std::set<std::string> pkeys{"time REAL"};
      for (const LogRun& r : p.runs) {
        for (const auto& sample : r.progress) {
          for (const auto& kv : sample) pkeys.insert(kv.first);
        }
      }
      out << pkeys.size() << " progress properties for each run\n";
      for (const std::string& k : pkeys) {
        checkKey(k, pw);
        out << k << "\n";
      }
      out << p.runs.size() << " runs\n";
      for (const LogRun& r : p.runs) {
        for (const auto& sample : r.progress) {
          for (const std::string& k : pkeys) {
            const auto it = sample.find(k);
            if (it != sample.end()) checkProgressValue(it->second, pw);
            out << (it != sample.end() ? it->second : std::string()) << ",";
          }
          out << ";";
        }
        out << "\n";
      }
    }
    out << ".\n";
  }
}

}  // namespace gg::bench
