// Parameter sweeps of a campaign and the explore-config settings they pass to every run.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gg/bench/campaign.h"
#include "gg/common/error.h"
#include "gg/config/campaign_loader.h"
#include "gg/config/explore_loader.h"

namespace gg::bench {
namespace {

namespace fs = std::filesystem;

const std::string kRoom = std::string(GG_CONFIGS_DIR) + "/explore/railing_room.yaml";

TEST(CampaignSweep, EveryCombinationIsAnExperimentFirstAxisSlowest) {
  Campaign c;
  c.configs = {"/x/room.yaml", "/x/hall.yaml"};
  c.methods = {"graph"};
  c.seeds = {1, 2};
  c.sweep = {{"planner.max_extension", {"1.0", "2.0"}}, {"gain.range_m", {"4", "5", "6"}}};
  EXPECT_NO_THROW(c.validate());
  const std::vector<CampaignExperiment> e = c.experiments();
  ASSERT_EQ(e.size(), 12u);
  EXPECT_EQ(e[0].name, "room_v1");
  EXPECT_EQ(e[5].name, "room_v6");
  EXPECT_EQ(e[6].name, "hall_v1");
  EXPECT_EQ(e[6].config, 1u);
  const Settings want4{{"planner.max_extension", "2.0"}, {"gain.range_m", "5"}};
  EXPECT_EQ(e[4].settings, want4);
  const std::vector<CampaignRun> runs = c.runs();
  ASSERT_EQ(runs.size(), 24u);
  EXPECT_EQ(runs[9].id(), "room_v5/graph_s2");
  EXPECT_EQ(runs[9].settings, e[4].settings);
  // Without a sweep: one experiment per world, named by it, no settings.
  c.sweep.clear();
  ASSERT_EQ(c.experiments().size(), 2u);
  EXPECT_EQ(c.runs()[0].id(), "room/graph_s1");
  EXPECT_TRUE(c.runs()[0].settings.empty());
}

TEST(CampaignSweep, ValidationNamesTheAxis) {
  Campaign c;
  c.configs = {"/x/room.yaml"};
  c.sweep = {{"planner.max_extension", {}},
             {"a b", {"1"}},
             {"gain.range_m", {"1"}},
             {"gain.range_m", {"2"}}};
  c.save_snapshots = "every:0";
  try {
    c.validate();
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* s : {"max_extension lists no value", "'a b'", "'gain.range_m' is listed twice",
                          "save_snapshots"}) {
      EXPECT_NE(m.find(s), std::string::npos) << m;
    }
  }
}

class CampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        fs::temp_directory_path() /
        ("gg_sweep_" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".yaml");
  }
  void TearDown() override { fs::remove(path_); }
  void write(const std::string& sweep) {
    std::ofstream(path_) << "name: sweep\nworlds: [" << kRoom << "]\nseeds: [1]\n" << sweep;
  }
  fs::path path_;
};

TEST_F(CampaignFile, SweepIsReadInTheFilesOrder) {
  write("sweep:\n  planner.max_extension: [1.5, 2.0]\n  gain.range_m: [4]\n");
  const Campaign c = config::loadCampaign(path_.string());
  ASSERT_EQ(c.sweep.size(), 2u);
  EXPECT_EQ(c.sweep[0].key, "planner.max_extension");
  EXPECT_EQ(c.sweep[0].values, (std::vector<std::string>{"1.5", "2.0"}));
  EXPECT_EQ(c.sweep[1].key, "gain.range_m");
  EXPECT_EQ(c.runs().size(), 4u);  // 2 combinations x 2 methods x 1 seed
}

TEST_F(CampaignFile, ABadSweepFailsBeforeAnythingRuns) {
  write("sweep:\n  planner.no_such_key: [1]\n");
  try {
    config::loadCampaign(path_.string());
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("railing_room_v1"), std::string::npos) << m;
    EXPECT_NE(m.find("no_such_key"), std::string::npos) << m;
  }
  write("sweep:\n  robot.radius: [-0.3]\n");
  EXPECT_THROW(config::loadCampaign(path_.string()), ConfigError);
  write("sweep: [1, 2]\n");
  EXPECT_THROW(config::loadCampaign(path_.string()), ConfigError);
}

TEST(ExploreSettings, OverrideKeysWithTheFilesChecks) {
  const config::ExploreFile plain = config::loadExploreFile(kRoom);
  const config::ExploreFile f = config::loadExploreFile(
      kRoom, {{"planner.max_extension", "1.7"}, {"robot.radius", "0.25"}, {"seed", "9"}});
  EXPECT_EQ(f.config.planner_params.at("max_extension"), "1.7");
  EXPECT_DOUBLE_EQ(f.config.robot.radius, 0.25);
  EXPECT_EQ(f.config.seed, 9u);
  EXPECT_NE(plain.config.robot.radius, 0.25);
  // A new section is created; its keys are checked like the file's.
  EXPECT_EQ(
      config::loadExploreFile(kRoom, {{"loop.max_speed_mps", "1.5"}}).config.loop.max_speed_mps,
      1.5);
  EXPECT_THROW(config::loadExploreFile(kRoom, {{"robot.radius", "-1"}}), ConfigError);
  EXPECT_THROW(config::loadExploreFile(kRoom, {{"robot.no_such_key", "1"}}), ConfigError);
  EXPECT_THROW(config::loadExploreFile(kRoom, {{"robot.radius.x", "1"}}), ConfigError);
  EXPECT_THROW(config::loadExploreFile(kRoom, {{"robot..radius", "1"}}), ConfigError);
  EXPECT_THROW(config::parseSetting("robot.radius"), ConfigError);
  EXPECT_EQ(config::parseSetting("a.b=c=d").second, "c=d");
}

}  // namespace
}  // namespace gg::bench
