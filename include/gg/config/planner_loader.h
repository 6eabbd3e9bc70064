#ifndef GG_CONFIG_PLANNER_LOADER_H_
#define GG_CONFIG_PLANNER_LOADER_H_

#include <map>
#include <string>

#include "gg/gain/gain_config.h"
#include "gg/hull/hull_config.h"

namespace gg::config {

/// A planning configuration file (configs/planner/*.yaml): the planner's parameters, the gain
/// and the hull. Every section is optional; what is absent keeps its default.
struct PlannerFile {
  /// The `planner` section as OMPL parameter strings, handed unchanged to
  /// `planner->params().setParams(map, /*ignoreUnknown=*/false)`: the keys are the
  /// declareParam names, so OMPL validates them and Benchmark logs record them.
  std::map<std::string, std::string> planner_params;
  gain::GainConfig gain;  ///< The `gain` section (`method: graph | unknown`, ...).
  hull::HullConfig hull;  ///< The `hull` section.
};

/// Loads a planning configuration. Unknown keys, wrong types, non-finite numbers and invalid
/// values are rejected. @throws InputError (missing or malformed file) or ConfigError naming the
/// file and the key.
PlannerFile loadPlannerFile(const std::string& path);

}  // namespace gg::config

#endif  // GG_CONFIG_PLANNER_LOADER_H_
