#ifndef GG_CONFIG_EXPLORE_PRINTER_H_
#define GG_CONFIG_EXPLORE_PRINTER_H_

#include <string>

#include "gg/config/explore_loader.h"

namespace gg::config {

/// The effective configuration of an exploration run as YAML that loadExploreFile() reads back
/// to the same configuration: every key the loader accepts with its value, defaults included
/// (`graphgain explore --print-config`). The world is an absolute path; `start` appears when
/// the file or the command line gave one; the planner section lists every declared parameter of
/// ExplorationRRG. Numbers are the shortest decimals that read back as the same doubles.
/// @throws ConfigError when the planner parameters are not ExplorationRRG's.
std::string exploreFileYaml(const ExploreFile& file);

}  // namespace gg::config

#endif  // GG_CONFIG_EXPLORE_PRINTER_H_
