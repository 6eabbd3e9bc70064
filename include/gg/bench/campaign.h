#ifndef GG_BENCH_CAMPAIGN_H_
#define GG_BENCH_CAMPAIGN_H_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gg::bench {

/// One exploration of a campaign: a `graphgain explore` process.
struct CampaignRun {
  std::string config;  ///< Explore config (absolute path).
  std::string world;   ///< Experiment name: the config's file stem.
  std::string method;  ///< graph | unknown.
  int seed = 1;
  /// Directory of the run below the campaign's `runs/`: "<world>/<method>_s<seed>".
  std::string id() const;
};

/// An exploration campaign (YAML, see configs/campaigns/): every world x method x seed.
struct Campaign {
  std::string name = "campaign";
  std::vector<std::string> configs;  ///< Explore configs (absolute paths), one experiment each.
  std::vector<std::string> methods{"graph", "unknown"};
  std::vector<int> seeds{1};
  std::optional<double> max_sim_time_s;  ///< Overrides every config's loop.max_sim_time_s.
  double timeout_s = 3600.0;             ///< Wall-clock limit per run (status Timeout).
  bool shadow_gain = true;  ///< Times the other gain on the same trees (the gain-time ratio).
  double progress_period_s = 5.0;  ///< Simulated seconds between progress samples in the logs.
  /// Passed to every run as `--save-snapshots`: the local iterations whose planning problems
  /// the runs save for `graphgain bench planner` (a list "3,10" or "every:N"); empty: none.
  std::string save_snapshots;

  /// @throws gg::ConfigError naming every invalid field (prefix `campaign`).
  void validate() const;
  /// Every run, world-major, then method, then seed (the order of the logs and of sharding).
  std::vector<CampaignRun> runs() const;
  /// The experiment names (config stems), in the order of `configs`.
  std::vector<std::string> worlds() const;
};

/// A slice of a campaign's runs for one job of a job array: run k belongs to shard
/// (k mod count) + 1, so shards are balanced over worlds and methods.
struct Shard {
  int index = 1;  ///< 1-based.
  int count = 1;
  bool owns(std::size_t run) const {
    return static_cast<int>(run % static_cast<std::size_t>(count)) == index - 1;
  }
  /// Parses "i/N" with 1 <= i <= N. @throws gg::ConfigError naming `--shard`.
  static Shard parse(const std::string& text);
};

}  // namespace gg::bench

#endif  // GG_BENCH_CAMPAIGN_H_
