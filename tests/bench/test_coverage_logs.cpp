// The coverage logs of a campaign: what a run's record, metrics.json and coverage.csv become in
// OMPL's log form, the database built from them, and the converter's columns against the one
// definition of metrics.json (docs/metrics.schema.json).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/metrics_schema.h"
#include <gtest/gtest.h>

#include "gg/bench/campaign_runner.h"
#include "gg/bench/coverage_logs.h"
#include "gg/common/error.h"

namespace gg::bench {
namespace {

namespace fs = std::filesystem;

TEST(CoverageLogs, TheConvertersColumnsAreTheSchemasDbAnnotations) {
  const YAML::Node schema = test::loadMetricsSchema();
  std::vector<test::SchemaColumn> want;
  test::collectColumns(schema, schema, "", &want);
  ASSERT_GE(want.size(), 10u);
  const std::vector<MetricColumn>& got = metricColumns();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].path, want[i].path) << i;
    EXPECT_EQ(got[i].column, want[i].column) << i;
  }
}

class CoverageLogsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(::testing::TempDir()) /
        ("gg_logs_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    campaign_.name = "unit";
    campaign_.configs = {std::string(GG_CONFIGS_DIR) + "/explore/railing_room.yaml"};
    campaign_.methods = {"graph", "unknown"};
    campaign_.seeds = {1};
    campaign_.progress_period_s = 5.0;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A finished run: its record, metrics and coverage samples every second up to 12 s; with
  // `storeys`, the per-storey columns of a world of two storeys.
  void writeRun(const std::string& method, bool storeys = false) {
    const fs::path run = dir_ / "runs" / "railing_room" / (method + "_s1");
    fs::create_directories(run);
    RunRecord r;
    r.status = RunStatus::kExact;
    r.exit_code = 0;
    r.wall_s = 2.5;
    r.max_rss_mb = 64.0;
    writeRunRecord(run.string(), r);
    std::ofstream(run / "metrics.json")
        << "{\"completed\": true, \"termination_reason\": \"no_candidates\", \"sim_time_s\": 12,"
           " \"time_to_95_s\": 10.5, \"time_to_99_s\": null, \"observed_coverage\": 0.975,"
           " \"collisions\": 0, \"wall\": {\"sim_speed\": 4.8, \"final_gain_ms\": {\"mean\": "
           "1.5}}}\n";
    std::ofstream csv(run / "coverage.csv");
    csv << "t_s,observed,floor,explored_volume_m3,distance_m"
        << (storeys ? ",graph_reach,observed_storey_0,graph_reach_storey_0,observed_storey_1,"
                      "graph_reach_storey_1"
                    : "")
        << "\n";
    for (int t = 0; t <= 12; ++t) {
      csv << t << ".00," << t / 12.0 * 0.975 << ",0.5," << 10 * t << ".000," << t << ".000";
      if (storeys) csv << ",0.5,0.9,0.8,0.1,0.0";
      csv << "\n";
    }
  }

  fs::path dir_;
  Campaign campaign_;
};

TEST_F(CoverageLogsTest, ARunsFiguresBecomeItsColumnsAndItsSamplesFollowThePeriod) {
  writeRun("graph");
  const CoverageLogs logs = buildCoverageLogs(campaign_, {dir_.string()});
  EXPECT_EQ(logs.missing, std::vector<std::string>{"railing_room/unknown_s1"});
  ASSERT_EQ(logs.experiments.size(), 1u);
  const LogExperiment& e = logs.experiments[0];
  EXPECT_EQ(e.name, "railing_room");
  ASSERT_EQ(e.planners.size(), 2u);
  EXPECT_EQ(e.planners[0].name, "geometric_GraphGain");
  ASSERT_EQ(e.planners[0].runs.size(), 1u);
  EXPECT_TRUE(e.planners[1].runs.empty());
  const LogRun& run = e.planners[0].runs[0];
  EXPECT_EQ(run.values.at("status ENUM"), "6");
  EXPECT_EQ(run.values.at("solved BOOLEAN"), "1");
  EXPECT_EQ(run.values.at("completed BOOLEAN"), "1");
  EXPECT_EQ(run.values.at("termination_reason TEXT"), "no_candidates");
  EXPECT_EQ(std::stod(run.values.at("time_to_95 REAL")), 10.5);
  EXPECT_EQ(run.values.at("time_to_99 REAL"), "");   // null: SQL NULL
  EXPECT_EQ(run.values.at("graph_reach REAL"), "");  // absent: SQL NULL
  EXPECT_EQ(run.values.at("collisions INTEGER"), "0");
  EXPECT_EQ(std::stod(run.values.at("gain_time REAL")), 1.5);
  EXPECT_EQ(std::stod(run.values.at("sim_speed REAL")), 4.8);
  // Samples at 0, 5 and 10 s, and the final state at 12 s.
  ASSERT_EQ(run.progress.size(), 4u);
  EXPECT_EQ(run.progress[1].at("time REAL"), "5.00");
  EXPECT_EQ(run.progress[3].at("time REAL"), "12.00");
  EXPECT_EQ(run.progress[3].at("distance REAL"), "12.000");
}

TEST_F(CoverageLogsTest, PerStoreyColumnsBecomeProgressPropertiesOfTheirOwn) {
  writeRun("graph", /*storeys=*/true);
  const CoverageLogs logs = buildCoverageLogs(campaign_, {dir_.string()});
  const LogRun& run = logs.experiments.at(0).planners.at(0).runs.at(0);
  ASSERT_EQ(run.progress.size(), 4u);
  EXPECT_EQ(run.progress[3].at("graph_reach REAL"), "0.5");
  EXPECT_EQ(run.progress[3].at("observed_storey_0 REAL"), "0.9");
  EXPECT_EQ(run.progress[3].at("graph_reach_storey_0 REAL"), "0.8");
  EXPECT_EQ(run.progress[3].at("observed_storey_1 REAL"), "0.1");
  EXPECT_EQ(run.progress[3].at("graph_reach_storey_1 REAL"), "0.0");
}

TEST_F(CoverageLogsTest, ARunWithoutMetricsHasEveryMetricColumnEmpty) {
  writeRun("graph");
  std::filesystem::remove(dir_ / "runs" / "railing_room" / "graph_s1" / "metrics.json");
  const CoverageLogs logs = buildCoverageLogs(campaign_, {dir_.string()});
  const LogRun& run = logs.experiments.at(0).planners.at(0).runs.at(0);
  for (const MetricColumn& c : metricColumns()) {
    ASSERT_EQ(run.values.count(c.column), 1u) << c.column;
    EXPECT_EQ(run.values.at(c.column), "") << c.column;
  }
}

TEST_F(CoverageLogsTest, TheDatabaseIsBuiltOrNothingIsLeft) {
  if (!fs::exists("/usr/bin/ompl_benchmark_statistics")) {
    GTEST_SKIP() << "ompl-demos is not installed (scripts/setup installs it)";
  }
  // One run with per-storey progress columns, one without: the script adds the columns it meets.
  writeRun("graph", /*storeys=*/true);
  writeRun("unknown");
  const CoverageLogs logs = buildCoverageLogs(campaign_, {dir_.string()});
  EXPECT_TRUE(logs.missing.empty());
  const std::string out = (dir_ / "db").string();
  writeCoverageDatabase(logs, out);
  EXPECT_GT(fs::file_size(fs::path(out) / "coverage.db"), 0u);
  EXPECT_TRUE(fs::exists(fs::path(out) / "logs" / "railing_room.log"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "coverage.db.tmp"));
  // A log the script cannot read: an error naming the script, and no database.
  const std::string bad = (dir_ / "bad.log").string();
  std::ofstream(bad) << "not a benchmark log\n";
  const std::string db = (dir_ / "bad.db").string();
  EXPECT_THROW(runBenchmarkStatistics({bad}, db, (dir_ / "bad_db.log").string()), InputError);
  EXPECT_FALSE(fs::exists(db));
  EXPECT_FALSE(fs::exists(db + ".tmp"));
}

TEST_F(CoverageLogsTest, ACorruptMetricsFileIsAnInputErrorNamingIt) {
  writeRun("graph");
  std::ofstream(dir_ / "runs" / "railing_room" / "graph_s1" / "metrics.json")
      << "{\"completed\": [1, 2";
  try {
    buildCoverageLogs(campaign_, {dir_.string()});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gg::bench
