#ifndef GG_BENCH_CAMPAIGN_H_
#define GG_BENCH_CAMPAIGN_H_

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gg::bench {

/// Explore-config settings (dotted key, YAML value), as `graphgain explore --set` takes them.
using Settings = std::vector<std::pair<std::string, std::string>>;

/// One axis of a parameter sweep: an explore-config key and the values it takes.
struct SweepAxis {
  std::string key;                  ///< Dotted key, e.g. "planner.max_extension".
  std::vector<std::string> values;  ///< YAML scalars as written.
};

/// One experiment of a campaign: a world (explore config) with one combination of the sweep.
struct CampaignExperiment {
  std::size_t config = 0;  ///< Index into Campaign::configs.
  /// "<world>" without a sweep, "<world>_v<k>" (k = 1, 2, ... over the combinations) with one.
  std::string name;
  Settings settings;  ///< The sweep's values for this experiment (empty without a sweep).
};

/// One exploration of a campaign: a `graphgain explore` process.
struct CampaignRun {
  std::string config;  ///< Explore config (absolute path).
  std::string world;   ///< Experiment name (see CampaignExperiment::name).
  std::string method;  ///< graph | unknown.
  int seed = 1;
  Settings settings;  ///< Passed as `--set key=value`.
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
  /// A parameter sweep: every combination of the axes' values (the first axis varies slowest)
  /// is its own experiment of every world, with the values as experiment parameters.
  std::vector<SweepAxis> sweep;

  /// @throws gg::ConfigError naming every invalid field (prefix `campaign`).
  void validate() const;
  /// Every run, experiment-major, then method, then seed (the order of the logs and of
  /// sharding).
  std::vector<CampaignRun> runs() const;
  /// The config stems, in the order of `configs`.
  std::vector<std::string> worlds() const;
  /// World-major, then the sweep's combinations.
  std::vector<CampaignExperiment> experiments() const;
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
