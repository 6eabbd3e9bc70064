#ifndef GG_SRC_CONFIG_PLANNER_SECTIONS_H_
#define GG_SRC_CONFIG_PLANNER_SECTIONS_H_

#include <string>

#include "yaml_reader.h"

#include "gg/config/planner_loader.h"

namespace gg::config {

/// Reads the `planner`, `gain` and `hull` sections of `top` into `out` with the rules of
/// loadPlannerFile() (one window, strict keys inside each section, validation); the caller
/// reads its other sections and calls top.finish(). Messages name `path`.
void readPlannerSections(YamlMap& top, const std::string& path, PlannerFile& out);

}  // namespace gg::config

#endif  // GG_SRC_CONFIG_PLANNER_SECTIONS_H_
