// graphgain: the command-line front end (world, scan, plan, explore, bench).
#include <cstdio>
#include <exception>
#include <map>

#include "commands.h"
#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "gg/common/error.h"

int main(int argc, char** argv) {
  CLI::App app{"graphgain: Graph Gain exploration and benchmarks for OMPL"};
  app.require_subcommand(1);
  std::map<std::string, gg::tools::Command> commands;
  commands["world"] = gg::tools::addWorldCommand(app);
  commands["scan"] = gg::tools::addScanCommand(app);
  commands["plan"] = gg::tools::addPlanCommand(app);
  commands["explore"] = gg::tools::addExploreCommand(app);
  commands["bench"] = gg::tools::addBenchCommand(app);
  CLI11_PARSE(app, argc, argv);
  // OMPL's informational output (parameter settings, planner set-up) would bury the tools' own;
  // warnings and errors still show.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::string name = app.get_subcommands().front()->get_name();
  try {
    return commands.at(name)();
  } catch (const gg::ConfigError& e) {
    std::fprintf(stderr, "graphgain %s: configuration error: %s\n", name.c_str(), e.what());
  } catch (const gg::InputError& e) {
    std::fprintf(stderr, "graphgain %s: input error: %s\n", name.c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graphgain %s: error: %s\n", name.c_str(), e.what());
  }
  return gg::tools::kExitBadInput;
}
