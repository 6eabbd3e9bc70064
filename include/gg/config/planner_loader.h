#ifndef GG_CONFIG_PLANNER_LOADER_H_
#define GG_CONFIG_PLANNER_LOADER_H_

#include <map>
#include <string>

#include "gg/gain/gain_config.h"
#include "gg/hull/hull_config.h"

namespace gg::config {

/// ExplorationRRG's parameter names of the sliding window's half extents in x and y (m).
inline constexpr char kWindowHalfXParam[] = "window_half_x";
inline constexpr char kWindowHalfYParam[] = "window_half_y";

/// A planning configuration file (configs/planner/*.yaml): the planner's parameters, the gain
/// and the hull. Every section is optional; what is absent keeps its default.
///
/// The planner grows its graph in a sliding window and the gain counts cells in one; they are
/// the same window. After loadPlannerFile() `planner_params` always holds `window_half_x` and
/// `window_half_y`, equal to `gain.window_half_extent_m` x and y (see loadPlannerFile() for
/// which one is derived from which).
struct PlannerFile {
  /// The `planner` section as OMPL parameter strings, handed unchanged to
  /// `planner->params().setParams(map, /*ignoreUnknown=*/false)`: the keys are the
  /// declareParam names, so OMPL validates them and Benchmark logs record them. The window
  /// keys are written in the shortest form that reads back as the gain's value.
  std::map<std::string, std::string> planner_params;
  gain::GainConfig gain;  ///< The `gain` section (`method: graph | unknown`, ...).
  hull::HullConfig hull;  ///< The `hull` section.
};

/// Loads a planning configuration. Unknown keys, wrong types, non-finite numbers and invalid
/// values are rejected.
///
/// One window, per axis x and y: when `planner.window_half_x` (`_y`) is given, the gain's
/// `window_half_extent_m` x (y) follows it; otherwise the planner's parameter is set from the
/// gain's value (given or default; both defaults are 15 m). When both are given they must be
/// equal. The window's z half extent is the gain's alone (the planner's window is 2-D).
/// @throws InputError (missing or malformed file) or ConfigError naming the file and the key;
/// for a window mismatch, the file and both keys with their values.
PlannerFile loadPlannerFile(const std::string& path);

/// The planner parameters with the sliding window filled in from the gain, for code that builds
/// a PlannerFile or a GainConfig itself: `window_half_x` and `window_half_y` set to
/// `gain.window_half_extent_m` x and y (the shortest decimal that reads back as the same
/// double), every other parameter unchanged. Hand the result to setParams() and the planner
/// grows its graph in exactly the window the gain counts in.
/// @throws ConfigError naming both keys when `params` already holds a window value that is not
/// a number or differs from the gain's.
std::map<std::string, std::string> plannerParamsWithWindow(
    const std::map<std::string, std::string>& params, const gain::GainConfig& gain);

}  // namespace gg::config

#endif  // GG_CONFIG_PLANNER_LOADER_H_
