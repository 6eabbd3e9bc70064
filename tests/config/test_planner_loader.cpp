#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "gg/common/error.h"
#include "gg/config/planner_loader.h"
#include "gg/planners/exploration_rrg.h"

namespace gg::config {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "gg_test_planner_loader";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

TEST(PlannerLoaderTest, EveryShippedPlannerConfigLoadsAndAppliesToTheRealPlanner) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
  space->setBounds(-1.0, 1.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(std::string(GG_CONFIGS_DIR) + "/planner")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    const PlannerFile f = loadPlannerFile(entry.path().string());
    planners::ExplorationRRG planner(si);
    EXPECT_TRUE(planner.params().setParams(f.planner_params, false)) << entry.path();
    EXPECT_FALSE(f.planner_params.empty());
  }
  EXPECT_GE(files, 2);
  const PlannerFile unknown =
      loadPlannerFile(std::string(GG_CONFIGS_DIR) + "/planner/dsvp_indoor_unknown_gain.yaml");
  EXPECT_EQ(unknown.gain.method, gain::GainMethod::kUnknown);
  EXPECT_EQ(unknown.hull.label_precedence[0], PointLabel::kOccupied);
  EXPECT_EQ(unknown.hull.narrow_gap_measure, hull::NarrowGapMeasure::kOpening);
}

TEST(PlannerLoaderTest, NarrowGapMeasureIsReadStrictly) {
  EXPECT_EQ(loadPlannerFile(writeTemp("chain.yaml", "hull: {narrow_gap_measure: chain}\n"))
                .hull.narrow_gap_measure,
            hull::NarrowGapMeasure::kChain);
  EXPECT_EQ(loadPlannerFile(writeTemp("opening.yaml", "hull: {narrow_gap_measure: opening}\n"))
                .hull.narrow_gap_measure,
            hull::NarrowGapMeasure::kOpening);
  EXPECT_EQ(loadPlannerFile(writeTemp("default.yaml", "hull: {}\n")).hull.narrow_gap_measure,
            hull::NarrowGapMeasure::kOpening);
}

TEST(PlannerLoaderTest, BadKeysTypesAndValuesAreNamed) {
  const auto expectError = [](const std::string& text, const std::string& needle) {
    const std::string path = writeTemp("bad.yaml", text);
    try {
      loadPlannerFile(path);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  expectError("gain: {method: magic}\n", "gain.method");
  expectError("gain: {range: 5}\n", "gain.range: unknown key");
  expectError("gain: {range_m: five}\n", "gain.range_m: expected a number");
  expectError("gain: {range_m: -1}\n", "range_m");
  expectError("gain: {ranking: {density_coeff: .nan}}\n", "gain.ranking.density_coeff");
  expectError("hull: {label_precedence: [occupied, unknown]}\n", "hull.label_precedence");
  expectError("hull: {max_edge_length: -1}\n", "max_edge_length");
  expectError("hull: {narrow_gap_measure: widest}\n", "hull.narrow_gap_measure");
  expectError("hull: {narrow_gap_measure: [chain]}\n", "hull.narrow_gap_measure");
  expectError("planner: {window_half_x: [1, 2]}\n", "planner.window_half_x");
  expectError("planer: {}\n", "planer: unknown key");
  // Unknown planner parameters are OMPL's to reject.
  const PlannerFile f = loadPlannerFile(writeTemp("typo.yaml", "planner: {window_half: 3}\n"));
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-1.0, 1.0);
  planners::ExplorationRRG planner(std::make_shared<ompl::base::SpaceInformation>(space));
  EXPECT_FALSE(planner.params().setParams(f.planner_params, false));
}

}  // namespace
}  // namespace gg::config
