#ifndef GG_TOOLS_COMMANDS_H_
#define GG_TOOLS_COMMANDS_H_

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "gg/config/world_loader.h"

namespace gg::tools {

/// A subcommand's body; it returns the process exit code.
using Command = std::function<int()>;

/// Exit codes of every graphgain command (documented in docs/tool.md).
constexpr int kExitOk = 0;
/// Bad input: a missing or corrupt file, an invalid key or value, a start outside the world or
/// not standable in the ground truth.
constexpr int kExitBadInput = 2;
/// Nothing to plan: the start is not valid in the robot's map, or no viewpoint was found.
constexpr int kExitNothingToPlan = 3;

/// Parses a start pose option ("x,y" or "x,y,yaw", finite numbers).
/// @throws ConfigError naming `option` and the text.
Pose2 parseStartOption(const std::string& option, const std::string& text);

/// Options shared by the commands that load a world.
struct WorldOptions {
  std::string config;
  std::string start;  // "x,y" or "x,y,yaw"
  double probe_z = 0.0;
  double mesh_resolution = 0.1;
  void add(CLI::App& app);
  config::WorldOverrides overrides(const CLI::App& app) const;
};

/// `graphgain world`: voxelize a world, write ground_truth.bt and top_view.png, print facts.
Command addWorldCommand(CLI::App& app);
/// `graphgain scan`: simulate LiDAR scans at the start pose into the robot's map.
Command addScanCommand(CLI::App& app);
/// `graphgain plan`: one local planning iteration (ExplorationRRG + hull + gain) at the start.
Command addPlanCommand(CLI::App& app);
/// `graphgain explore`: a whole exploration run (metrics, CSV data, map.bt, pictures).
Command addExploreCommand(CLI::App& app);
/// `graphgain bench explore|merge`: exploration campaigns, OMPL logs, coverage.db.
Command addBenchCommand(CLI::App& app);

}  // namespace gg::tools

#endif  // GG_TOOLS_COMMANDS_H_
