#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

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
    // One window: the planner grows its graph where the gain counts.
    EXPECT_EQ(planner.getWindowHalfX(), f.gain.window_half_extent_m.x()) << entry.path();
    EXPECT_EQ(planner.getWindowHalfY(), f.gain.window_half_extent_m.y()) << entry.path();
  }
  EXPECT_GE(files, 1);
  const PlannerFile indoor =
      loadPlannerFile(std::string(GG_CONFIGS_DIR) + "/planner/dsvp_indoor.yaml");
  EXPECT_EQ(indoor.gain.method, gain::GainMethod::kGraph);
  EXPECT_EQ(indoor.hull.label_precedence[0], PointLabel::kOccupied);
  EXPECT_EQ(indoor.hull.narrow_gap_measure, hull::NarrowGapMeasure::kOpening);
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

// The planner's window after setParams(), as (x, y).
std::pair<double, double> plannerWindow(const std::map<std::string, std::string>& params) {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-1.0, 1.0);
  planners::ExplorationRRG planner(std::make_shared<ompl::base::SpaceInformation>(space));
  EXPECT_TRUE(planner.params().setParams(params, false));
  return {planner.getWindowHalfX(), planner.getWindowHalfY()};
}

// Loads `text` from a file named after the running test (ctest runs tests in parallel).
PlannerFile load(const std::string& text) {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return loadPlannerFile(writeTemp(name + ".yaml", text));
}

TEST(PlannerLoaderTest, GainWindowFollowsThePlannersWindow) {
  const PlannerFile f = load("planner: {window_half_x: 10, window_half_y: 12.5}\n");
  EXPECT_EQ(f.gain.window_half_extent_m, Vec3(10.0, 12.5, 5.0));  // z stays the gain's
  EXPECT_EQ(f.planner_params.at("window_half_x"), "10");
  EXPECT_EQ(f.planner_params.at("window_half_y"), "12.5");
  EXPECT_EQ(plannerWindow(f.planner_params), std::make_pair(10.0, 12.5));
  // Per axis: only x given, y keeps the (shared) default.
  const PlannerFile x = load("planner: {window_half_x: 7}\n");
  EXPECT_EQ(x.gain.window_half_extent_m, Vec3(7.0, 15.0, 5.0));
  EXPECT_EQ(plannerWindow(x.planner_params), std::make_pair(7.0, 15.0));
}

TEST(PlannerLoaderTest, PlannersWindowFollowsTheGainsWindow) {
  const PlannerFile f = load("gain: {window_half_extent_m: [8, 9.25, 4]}\n");
  EXPECT_EQ(f.planner_params.at("window_half_x"), "8");
  EXPECT_EQ(f.planner_params.at("window_half_y"), "9.25");
  EXPECT_EQ(plannerWindow(f.planner_params), std::make_pair(8.0, 9.25));
  // With a planner section that does not name the window.
  const PlannerFile g =
      load("planner: {max_new_nodes: 50}\ngain: {window_half_extent_m: [8, 9.25, 4]}\n");
  EXPECT_EQ(g.planner_params.at("max_new_nodes"), "50");
  EXPECT_EQ(plannerWindow(g.planner_params), std::make_pair(8.0, 9.25));
  // Neither given: both keep the shared 15 m default, and the planner is told so.
  const PlannerFile n = load("hull: {}\n");
  EXPECT_EQ(n.gain.window_half_extent_m, gain::GainConfig().window_half_extent_m);
  EXPECT_EQ(plannerWindow(n.planner_params), std::make_pair(15.0, 15.0));
}

TEST(PlannerLoaderTest, BothWindowsGivenMustAgree) {
  // Equal values written differently are one window.
  const PlannerFile f = load(
      "planner: {window_half_x: 12.0, window_half_y: 9}\n"
      "gain: {window_half_extent_m: [12, 9.0, 3]}\n");
  EXPECT_EQ(f.gain.window_half_extent_m, Vec3(12.0, 9.0, 3.0));
  EXPECT_EQ(plannerWindow(f.planner_params), std::make_pair(12.0, 9.0));
  const auto mismatch = [](const std::string& text, const std::vector<std::string>& needles) {
    try {
      loadPlannerFile(writeTemp("mismatch.yaml", text));
      ADD_FAILURE() << "no error for: " << text;
    } catch (const ConfigError& e) {
      for (const std::string& n : needles) {
        EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << n << " in " << e.what();
      }
    }
  };
  mismatch("planner: {window_half_x: 12}\ngain: {window_half_extent_m: [15, 15, 5]}\n",
           {"mismatch.yaml", "planner.window_half_x (12)", "gain.window_half_extent_m.x (15)",
            "differ"});
  // Only y given in the planner, and it differs from the gain's y.
  mismatch("planner: {window_half_y: 9}\ngain: {window_half_extent_m: [15, 8, 5]}\n",
           {"mismatch.yaml", "planner.window_half_y (9)", "gain.window_half_extent_m.y (8)"});
  // The planner's window is validated under its own key.
  mismatch("planner: {window_half_x: 0}\n", {"mismatch.yaml", "planner.window_half_x", "> 0"});
  mismatch("planner: {window_half_y: -3}\n", {"planner.window_half_y", "> 0"});
  mismatch("planner: {window_half_x: wide}\n", {"planner.window_half_x", "expected a number"});
}

TEST(PlannerLoaderTest, PlannerParamsWithWindowKeepsProgrammaticConfigsConsistent) {
  gain::GainConfig g;
  g.window_half_extent_m = Vec3(0.1 + 0.2, 20.0, 5.0);  // 0.30000000000000004
  const std::map<std::string, std::string> params =
      plannerParamsWithWindow({{"max_new_nodes", "50"}}, g);
  EXPECT_EQ(params.size(), 3u);
  EXPECT_EQ(params.at("max_new_nodes"), "50");
  // The string reads back as exactly the gain's double.
  EXPECT_EQ(plannerWindow(params), std::make_pair(0.1 + 0.2, 20.0));
  // A window value already present must be the gain's.
  EXPECT_EQ(plannerParamsWithWindow({{"window_half_y", "20.0"}}, g).at("window_half_y"), "20");
  try {
    plannerParamsWithWindow({{"window_half_y", "19"}}, g);
    ADD_FAILURE() << "accepted a second window";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("window_half_y ('19')"), std::string::npos) << what;
    EXPECT_NE(what.find("gain.window_half_extent_m.y (20)"), std::string::npos) << what;
  }
  EXPECT_THROW(plannerParamsWithWindow({{"window_half_x", "wide"}}, g), ConfigError);
  EXPECT_THROW(plannerParamsWithWindow({{"window_half_x", "0.3 m"}}, g), ConfigError);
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
  // Planner parameters are checked against ExplorationRRG's declareParam names and setters
  // when the file is read (a campaign fails before any run builds a planner).
  expectError("planner: {window_half: 3}\n", "planner.window_half: unknown parameter");
  expectError("planner: {max_extension: -1}\n", "planner.max_extension: value '-1'");
  expectError("planner: {max_new_nodes: many}\n", "planner.max_new_nodes");
  // The names OMPL's ParamSet knows are exactly what the loader accepts.
  const PlannerFile f =
      loadPlannerFile(writeTemp("fine.yaml", "planner: {max_extension: 2.5, goal_bias: 0.1}\n"));
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(-1.0, 1.0);
  planners::ExplorationRRG planner(std::make_shared<ompl::base::SpaceInformation>(space));
  EXPECT_TRUE(planner.params().setParams(f.planner_params, false));
}

}  // namespace
}  // namespace gg::config
