// `graphgain explore --print-config`: the effective configuration as YAML that loads back to
// the same configuration and holds every key the loader accepts.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "yaml_reader.h"
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "gg/config/explore_loader.h"
#include "gg/config/explore_printer.h"
#include "gg/config/planner_loader.h"

namespace gg::config {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "gg_test_explore_printer";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

// The dotted keys of every scalar and list of a YAML mapping.
void leaves(const YAML::Node& map, const std::string& prefix, std::set<std::string>* out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      leaves(kv.second, key + ".", out);
    } else {
      out->insert(key);
    }
  }
}

void expectSameConfig(const ExploreFile& a, const ExploreFile& b, const std::string& what) {
  EXPECT_EQ(fs::absolute(a.world).lexically_normal(), fs::absolute(b.world).lexically_normal())
      << what;
  EXPECT_EQ(a.config.seed, b.config.seed) << what;
  EXPECT_EQ(a.config.shadow_gain, b.config.shadow_gain) << what;
  EXPECT_TRUE(a.config.robot == b.config.robot) << what;
  EXPECT_TRUE(a.config.sensor == b.config.sensor) << what;
  EXPECT_TRUE(a.config.map == b.config.map) << what;
  EXPECT_TRUE(a.config.gain == b.config.gain) << what;
  EXPECT_TRUE(a.config.hull == b.config.hull) << what;
}

TEST(ExplorePrinter, EveryShippedConfigPrintsAsYamlThatLoadsBackToItself) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(std::string(GG_CONFIGS_DIR) + "/explore")) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const ExploreFile original = loadExploreFile(e.path().string());
    const std::string printed = exploreFileYaml(original);
    const ExploreFile back = loadExploreFile(writeTemp(e.path().filename().string(), printed));
    expectSameConfig(original, back, e.path().string());
    EXPECT_EQ(exploreFileYaml(back), printed) << e.path();
  }
  EXPECT_GE(files, 3);
}

TEST(ExplorePrinter, ThePrintedConfigHoldsEveryKeyTheLoaderAccepts) {
  // A start with a probe height, so that the loader's optional keys are asked for too.
  const ExploreFile f =
      loadExploreFile(std::string(GG_CONFIGS_DIR) + "/explore/railing_room.yaml",
                      {{"start.x", "1.5"}, {"start.y", "2"}, {"start.probe_z", "0.8"}});
  const std::string printed = exploreFileYaml(f);
  std::set<std::string> printed_keys;
  leaves(YAML::Load(printed), "", &printed_keys);
  std::set<std::string> asked;
  {
    KeyRecorder recorder;
    loadExploreFile(writeTemp("full.yaml", printed));
    asked = recorder.keys();
  }
  // Sections are asked for as well: keep the keys no other key extends.
  std::set<std::string> asked_leaves;
  for (const std::string& k : asked) {
    const auto next = asked.upper_bound(k);
    if (next == asked.end() || next->rfind(k + ".", 0) != 0) asked_leaves.insert(k);
  }
  for (const std::string& k : asked_leaves)
    EXPECT_EQ(printed_keys.count(k), 1u) << "unprinted " << k;
  for (const std::string& k : printed_keys) EXPECT_EQ(asked_leaves.count(k), 1u) << "unread " << k;
  EXPECT_GT(printed_keys.size(), 80u);
  EXPECT_EQ(printed_keys.count("start.probe_z"), 1u);
  EXPECT_EQ(printed_keys.count("gain.ranking.density_coeff"), 1u);
  EXPECT_EQ(printed_keys.count("planner.saturation_attempts"), 1u);
}

TEST(ExplorePrinter, OverridesAndExplorationDefaultsAreWhatItPrints) {
  const std::string minimal = writeTemp(
      "minimal.yaml", "world: " + std::string(GG_CONFIGS_DIR) + "/worlds/railing_room.yaml\n");
  const ExploreFile f = loadExploreFile(minimal, {{"loop.max_speed_mps", "1.25"}});
  const YAML::Node printed = YAML::Load(exploreFileYaml(f));
  EXPECT_EQ(printed["loop"]["max_speed_mps"].as<std::string>(), "1.25");
  // Exploration defaults differ from the library's where a decision says so.
  EXPECT_EQ(printed["gain"]["ranking"]["density_coeff"].as<double>(), 0.0);
  EXPECT_EQ(gain::GainConfig().ranking.density_coeff, 0.1);
  EXPECT_TRUE(printed["map"]["keep_occupied"].as<bool>());
  EXPECT_EQ(printed["robot"]["unobserved_floor"].as<std::string>(), "assume_level");
  EXPECT_EQ(printed["planner"]["mode"].as<std::string>(), "exploration");
  EXPECT_FALSE(printed["start"]);  // the world file's start is the world's, not the config's
  EXPECT_EQ(printed["world"].as<std::string>().front(), '/');
}

}  // namespace
}  // namespace gg::config
