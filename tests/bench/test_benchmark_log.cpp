// OMPL's benchmark log format, campaigns and shards.
#include <cmath>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "gg/bench/benchmark_log.h"
#include "gg/bench/campaign.h"
#include "gg/common/error.h"
#include "gg/config/campaign_loader.h"

namespace gg::bench {
namespace {

LogExperiment smallExperiment() {
  LogExperiment e;
  e.name = "two_rooms";
  e.parameters["window_half_x REAL"] = "15";
  e.host = "host";
  e.date = "2026-12-17 06:00:00";
  e.setup = "line one\nline two";
  e.cpuinfo = "cpu";
  e.seed = 3;
  e.max_time_s = 60;
  e.run_count = 2;
  e.total_time_s = 1.5;
  LogPlanner p;
  p.name = "geometric_GraphGain";
  p.common["gain.method"] = "graph";
  p.has_progress = true;
  LogRun a, b;
  a.values = {{"status ENUM", "6"}, {"time REAL", "0.5"}};
  a.progress = {{{"time REAL", "0"}, {"observed_coverage REAL", "0.1"}},
                {{"time REAL", "5"}, {"observed_coverage REAL", "0.9"}}};
  b.values = {{"status ENUM", "7"}};  // a crash: no time, an empty value
  p.runs = {a, b};
  e.planners = {p};
  return e;
}

// The text ompl_benchmark_statistics parses (doc/markdown/benchmark.md, saveResultsToStream).
TEST(BenchmarkLog, WritesOmplsFormat) {
  std::ostringstream out;
  writeBenchmarkLog(out, "graphgain-0.1.0_ompl-1.5.2", smallExperiment());
  const std::string expected =
      "OMPL version graphgain-0.1.0_ompl-1.5.2\n"
      "Experiment two_rooms\n"
      "1 experiment properties\n"
      "window_half_x REAL = 15\n"
      "Running on host\n"
      "Starting at 2026-12-17 06:00:00\n"
      "<<<|\nline one\nline two\n|>>>\n"
      "<<<|\ncpu\n|>>>\n"
      "3 is the random seed\n"
      "60 seconds per run\n"
      "0 MB per run\n"
      "2 runs per planner\n"
      "1.5 seconds spent to collect the data\n"
      "1 enum type\n"
      "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
      "Approximate solution|Exact solution|Crash|Unknown status\n"
      "1 planners\n"
      "geometric_GraphGain\n"
      "1 common properties\n"
      "gain.method = graph\n"
      "2 properties for each run\n"
      "status ENUM\n"
      "time REAL\n"
      "2 runs\n"
      "6; 0.5; \n"
      "7; ; \n"
      "2 progress properties for each run\n"
      "observed_coverage REAL\n"
      "time REAL\n"
      "2 runs\n"
      "0.1,0,;0.9,5,;\n"
      "\n"
      ".\n";
  EXPECT_EQ(out.str(), expected);
}

TEST(BenchmarkLog, RejectsWhatTheFormatCannotCarry) {
  std::ostringstream out;
  LogExperiment e = smallExperiment();
  e.name = "two rooms";
  EXPECT_THROW(writeBenchmarkLog(out, "v", e), ConfigError);
  e = smallExperiment();
  e.planners[0].runs[0].values["time REAL"] = "1; 2";
  EXPECT_THROW(writeBenchmarkLog(out, "v", e), ConfigError);
  e = smallExperiment();
  e.planners[0].runs[0].values["no_type"] = "1";
  EXPECT_THROW(writeBenchmarkLog(out, "v", e), ConfigError);
  e = smallExperiment();
  e.planners[0].runs[0].progress[0]["time REAL"] = "1,5";
  EXPECT_THROW(writeBenchmarkLog(out, "v", e), ConfigError);
}

TEST(BenchmarkLog, StatusNamesRoundTripInOmplsOrder) {
  EXPECT_EQ(static_cast<int>(RunStatus::kTimeout), 4);
  EXPECT_EQ(static_cast<int>(RunStatus::kExact), 6);
  EXPECT_EQ(static_cast<int>(RunStatus::kCrash), 7);
  for (int i = 0; i <= 8; ++i) {
    const auto s = static_cast<RunStatus>(i);
    EXPECT_EQ(parseRunStatus(toString(s)), s);
  }
  EXPECT_FALSE(parseRunStatus("solved"));
  EXPECT_EQ(formatReal(0.1), "0.1");
  EXPECT_EQ(formatReal(std::nan("")), "nan");
}

TEST(Campaign, ShardsPartitionTheRuns) {
  Campaign c;
  c.configs = {"/a/room.yaml", "/b/hall.yaml"};
  c.seeds = {1, 2, 3};
  const std::vector<CampaignRun> runs = c.runs();
  ASSERT_EQ(runs.size(), 12U);
  EXPECT_EQ(runs[0].id(), "room/graph_s1");
  EXPECT_EQ(runs[11].id(), "hall/unknown_s3");
  for (int n : {1, 2, 5}) {
    std::set<std::size_t> seen;
    for (int i = 1; i <= n; ++i) {
      const Shard s = Shard::parse(std::to_string(i) + "/" + std::to_string(n));
      for (std::size_t k = 0; k < runs.size(); ++k) {
        if (s.owns(k)) {
          EXPECT_TRUE(seen.insert(k).second);
        }
      }
    }
    EXPECT_EQ(seen.size(), runs.size());
  }
  for (const char* bad : {"0/2", "3/2", "1", "a/b", "1/2x", "-1/2"}) {
    EXPECT_THROW(Shard::parse(bad), ConfigError) << bad;
  }
}

TEST(Campaign, ValidatesEveryField) {
  Campaign c;
  c.configs = {"/a/room.yaml", "/b/room.yaml"};  // same experiment name twice
  c.methods = {"graph", "frontier"};
  c.seeds = {1, 1};
  c.timeout_s = -1.0;
  try {
    c.validate();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const char* key : {"worlds", "methods", "seeds", "timeout_s"}) {
      EXPECT_NE(m.find(key), std::string::npos) << m;
    }
  }
}

TEST(Campaign, ShippedCampaignsLoad) {
  const std::pair<const char*, std::size_t> shipped[] = {{"/campaigns/demo.yaml", 18},
                                                         {"/campaigns/acceptance.yaml", 30}};
  for (const auto& [name, runs] : shipped) {
    const Campaign c = config::loadCampaign(std::string(GG_CONFIGS_DIR) + name);
    EXPECT_EQ(c.runs().size(), runs) << name;
  }
  EXPECT_THROW(config::loadCampaign(std::string(GG_CONFIGS_DIR) + "/campaigns/missing.yaml"),
               InputError);
}

}  // namespace
}  // namespace gg::bench
