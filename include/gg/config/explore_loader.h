#ifndef GG_CONFIG_EXPLORE_LOADER_H_
#define GG_CONFIG_EXPLORE_LOADER_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gg/config/world_loader.h"
#include "gg/explore/explore_config.h"

namespace gg::config {

/// An exploration configuration file (configs/explore/*.yaml): the world, and the robot,
/// sensor, map, planner, gain, hull and loop settings of one run.
struct ExploreFile {
  std::string world;         ///< The world file, resolved relative to the config file.
  WorldOverrides overrides;  ///< `start` ({x, y, yaw}) and `probe_z` when given.
  explore::ExploreConfig config;
};

/// Loads an exploration configuration. Every section is optional except `world`; absent keys
/// keep graphgain's defaults (DSVP's indoor values, CMU's vehicle limits). Unknown keys, wrong
/// types, non-finite numbers and invalid values are rejected naming the file and the key.
/// `settings` (dotted key, YAML value; `graphgain explore --set`, a campaign's sweep) replace
/// or add keys of the file before it is read, with the same checks.
/// @throws InputError (missing or malformed file) or ConfigError.
using Settings = std::vector<std::pair<std::string, std::string>>;
ExploreFile loadExploreFile(const std::string& path, const Settings& settings = {});

/// Parses "key=value" (`--set`). @throws ConfigError naming the text when there is no '='.
std::pair<std::string, std::string> parseSetting(const std::string& text);

}  // namespace gg::config

#endif  // GG_CONFIG_EXPLORE_LOADER_H_
