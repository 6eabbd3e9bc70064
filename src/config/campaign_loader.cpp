#include "gg/config/campaign_loader.h"

#include <filesystem>

#include "yaml_reader.h"

#include "gg/common/error.h"
#include "gg/config/explore_loader.h"

namespace gg::config {

bench::Campaign loadCampaign(const std::string& path) {
  YamlMap top(loadYamlFile(path), path, "");
  bench::Campaign c;
  c.name = top.string("name", std::filesystem::path(path).stem().string());
  const std::filesystem::path dir = std::filesystem::absolute(path).parent_path();
  for (const std::string& w : top.strings("worlds", {})) {
    const std::filesystem::path p(w);
    c.configs.push_back((p.is_absolute() ? p : dir / p).lexically_normal().string());
  }
  if (!top.has("worlds")) top.fail("worlds", "is required (explore configs, one per world)");
  c.methods = top.strings("methods", c.methods);
  if (top.has("seeds")) {
    c.seeds.clear();
    for (const long long s : top.wholes("seeds", {}, 0, 2147483647)) {
      c.seeds.push_back(static_cast<int>(s));
    }
  }
  if (top.has("max_sim_time_s")) c.max_sim_time_s = top.number("max_sim_time_s");
  c.timeout_s = top.number("timeout_s", c.timeout_s);
  c.shadow_gain = top.boolean("shadow_gain", c.shadow_gain);
  c.progress_period_s = top.number("progress_period_s", c.progress_period_s);
  c.save_snapshots = top.string("save_snapshots", c.save_snapshots);
  if (top.has("sweep")) {
    // A mapping of dotted explore-config keys to lists of values, in the file's order.
    YamlMap axes = top.map("sweep");
    for (const std::string& key : axes.keys()) {
      c.sweep.push_back(bench::SweepAxis{key, axes.strings(key, {})});
    }
    axes.finish();
  }
  top.finish();
  try {
    c.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  for (const std::string& config : c.configs) {
    if (!std::filesystem::exists(config)) {
      throw InputError(path + ": worlds: explore config '" + config + "' does not exist");
    }
  }
  // Every experiment's settings are checked against its config before anything runs.
  for (const bench::CampaignExperiment& e : c.experiments()) {
    try {
      loadExploreFile(c.configs[e.config], e.settings);
    } catch (const ConfigError& err) {
      if (e.settings.empty()) throw;
      throw ConfigError(path + ": sweep (experiment " + e.name + "): " + err.what());
    }
  }
  return c;
}

}  // namespace gg::config
