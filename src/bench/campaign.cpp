#include "gg/bench/campaign.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "gg/common/config_checks.h"
#include "gg/common/error.h"

namespace gg::bench {

std::string CampaignRun::id() const { return world + "/" + method + "_s" + std::to_string(seed); }

std::vector<std::string> Campaign::worlds() const {
  std::vector<std::string> out;
  for (const std::string& c : configs) out.push_back(std::filesystem::path(c).stem().string());
  return out;
}

void Campaign::validate() const {
  ConfigChecker c("campaign");
  c.word("name", name);
  if (configs.empty()) c.require(false, "worlds: lists no explore config");
  std::set<std::string> stems;
  for (const std::string& w : worlds()) {
    if (!stems.insert(w).second) c.require(false, "worlds: two configs are named '" + w + "'");
    if (w.find_first_of(" \t") != std::string::npos) {
      c.require(false, "worlds: config name '" + w + "' contains whitespace");
    }
  }
  if (methods.empty()) c.require(false, "methods: lists no method");
  std::set<std::string> seen_methods;
  for (const std::string& m : methods) {
    if (m != "graph" && m != "unknown")
      c.require(false, "methods: '" + m + "' is not graph or unknown");
    if (!seen_methods.insert(m).second) c.require(false, "methods: '" + m + "' is listed twice");
  }
  if (seeds.empty()) c.require(false, "seeds: lists no seed");
  std::set<int> seen_seeds;
  for (int s : seeds) {
    if (s < 0) c.require(false, "seeds: " + std::to_string(s) + " is negative");
    if (!seen_seeds.insert(s).second)
      c.require(false, "seeds: " + std::to_string(s) + " is listed twice");
  }
  if (max_sim_time_s) c.positive("max_sim_time_s", *max_sim_time_s);
  c.positive("timeout_s", timeout_s);
  c.positive("progress_period_s", progress_period_s);
  std::set<std::string> keys;
  for (const SweepAxis& a : sweep) {
    if (a.key.empty() || a.key.find_first_of(" \t=") != std::string::npos) {
      c.require(false, "sweep: '" + a.key + "' is not a dotted key");
    }
    if (!keys.insert(a.key).second) c.require(false, "sweep: '" + a.key + "' is listed twice");
    if (a.values.empty()) c.require(false, "sweep: " + a.key + " lists no value");
  }
  if (!save_snapshots.empty()) {
    const bool every = save_snapshots.rfind("every:", 0) == 0 && save_snapshots.size() > 6 &&
                       save_snapshots.find_first_not_of("0123456789", 6) == std::string::npos &&
                       std::stol(save_snapshots.substr(6)) > 0;
    const bool list = save_snapshots.find_first_not_of("0123456789,") == std::string::npos &&
                      save_snapshots.front() != ',' && save_snapshots.back() != ',' &&
                      save_snapshots.find(",,") == std::string::npos;
    c.require(every || list, "save_snapshots: '" + save_snapshots +
                                 "' is neither a list of iterations (3,10) nor every:N (N > 0)");
  }
  c.throwIfAny();
}

std::vector<CampaignExperiment> Campaign::experiments() const {
  // The sweep's combinations, the first axis varying slowest.
  std::vector<Settings> combos{Settings{}};
  for (const SweepAxis& axis : sweep) {
    std::vector<Settings> next;
    for (const Settings& c : combos) {
      for (const std::string& v : axis.values) {
        Settings s = c;
        s.emplace_back(axis.key, v);
        next.push_back(std::move(s));
      }
    }
    combos = std::move(next);
  }
  std::vector<CampaignExperiment> out;
  const std::vector<std::string> names = worlds();
  for (std::size_t w = 0; w < configs.size(); ++w) {
    for (std::size_t k = 0; k < combos.size(); ++k) {
      const std::string name = sweep.empty() ? names[w] : names[w] + "_v" + std::to_string(k + 1);
      out.push_back(CampaignExperiment{w, name, combos[k]});
    }
  }
  return out;
}

std::vector<CampaignRun> Campaign::runs() const {
  std::vector<CampaignRun> out;
  for (const CampaignExperiment& e : experiments()) {
    for (const std::string& m : methods) {
      for (int s : seeds) out.push_back(CampaignRun{configs[e.config], e.name, m, s, e.settings});
    }
  }
  return out;
}

Shard Shard::parse(const std::string& text) {
  Shard s;
  const std::size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string n = text.substr(slash + 1);
    s.count = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw ConfigError("--shard '" + text + "': expected i/N, e.g. 2/4");
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw ConfigError("--shard '" + text + "': need 1 <= i <= N");
  }
  return s;
}

}  // namespace gg::bench
