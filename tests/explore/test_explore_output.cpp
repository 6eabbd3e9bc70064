// The run files that gg::explore writes: metrics.json against its one definition
// (docs/metrics.schema.json), the CSV layouts, and the atomic writer they all go through.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/metrics_schema.h"
#include <gtest/gtest.h>

#include "gg/common/atomic_file.h"
#include "gg/common/error.h"
#include "gg/explore/explore_output.h"

namespace gg::explore {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> keysOf(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.as<std::string>());
  return keys;
}

std::vector<std::string> requiredOf(const YAML::Node& schema) {
  return schema["required"].as<std::vector<std::string>>();
}

// A result with every optional part present, so that each key of the file appears.
ExploreResult sampleResult() {
  ExploreResult r;
  r.termination = Termination::kSimTimeCap;
  r.completed = true;
  r.sim_time_s = 12.5;
  r.distance_m = 7.25;
  r.time_to_95_s = 10.0;
  r.coverage.reachable_m2 = 100.0;
  r.coverage.observed_m2 = 96.0;
  r.coverage.floor_m2 = 50.0;
  r.graph_reach = 0.5;
  CollisionEvent c;
  c.t_s = 3.0;
  c.reason = "body overlaps a solid cell";
  c.kind = world::RefusalKind::kBodyCollision;
  r.collisions.push_back(c);
  r.given_up_frontiers.push_back({4.0, Vec2(1.5, -2.0), 3, "not_seen_from_the_graph"});
  r.frontiers_left = 7;
  r.reach_plans = 4;
  r.reach_plans_found = 3;
  IterationRecord it;
  it.wall.gain_ms = 2.0;
  r.iterations.push_back(it);
  r.coverage_samples.push_back({0.0, 0.1, 0.05, 3.0, 0.0, 0.0, {}, {}});
  r.coverage_samples.push_back({1.0, 0.2, 0.1, 6.0, 1.5, 0.25, {}, {}});
  r.storeys.push_back({0.2, 300.0, 0.5, 0.25, true});
  return r;
}

TEST(ExploreOutput, MetricsJsonHasExactlyTheSchemasKeysInItsOrder) {
  const YAML::Node schema = test::loadMetricsSchema();
  RunInfo info;
  info.method = "graph";
  const YAML::Node m = YAML::Load(metricsJson(sampleResult(), info, ExploreConfig()));
  ASSERT_TRUE(m.IsMap());
  EXPECT_EQ(keysOf(m), requiredOf(schema));
  EXPECT_EQ(keysOf(m), keysOf(schema["properties"]));

  const YAML::Node wall = schema["properties"]["wall"];
  EXPECT_EQ(keysOf(m["wall"]), requiredOf(wall));
  const YAML::Node phase = schema["$defs"]["phase"];
  for (const auto& kv : wall["properties"]) {
    const YAML::Node p = test::resolveRef(schema, kv.second);
    if (!p["properties"]) continue;
    EXPECT_EQ(keysOf(m["wall"][kv.first.as<std::string>()]), requiredOf(phase))
        << kv.first.as<std::string>();
  }
  const YAML::Node event = schema["properties"]["collision_events"]["items"];
  ASSERT_EQ(m["collision_events"].size(), 1u);
  EXPECT_EQ(keysOf(m["collision_events"][0]), requiredOf(event));
  EXPECT_EQ(m["collision_events"][0]["kind"].as<std::string>(), "body_collision");
  const YAML::Node given_up = schema["properties"]["given_up_frontiers"]["items"];
  ASSERT_EQ(m["given_up_frontiers"].size(), 1u);
  EXPECT_EQ(keysOf(m["given_up_frontiers"][0]), requiredOf(given_up));
  EXPECT_EQ(m["given_up_frontiers"][0]["reason"].as<std::string>(), "not_seen_from_the_graph");
  EXPECT_EQ(m["given_up_frontiers"][0]["frontiers"].as<int>(), 3);
  EXPECT_EQ(m["frontiers_left"].as<int>(), 7);
  EXPECT_EQ(m["reach_plans"].as<int>(), 4);
  EXPECT_EQ(m["reach_plans_found"].as<int>(), 3);
  const YAML::Node storey = schema["properties"]["storeys"]["items"];
  ASSERT_EQ(m["storeys"].size(), 1u);
  EXPECT_EQ(keysOf(m["storeys"][0]), requiredOf(storey));
  EXPECT_TRUE(m["storeys"][0]["visited"].as<bool>());
  EXPECT_DOUBLE_EQ(m["storeys"][0]["reachable_area_m2"].as<double>(), 300.0);
}

TEST(ExploreOutput, AFigureThatWasNeverReachedIsNull) {
  RunInfo info;
  info.method = "unknown";
  const YAML::Node m = YAML::Load(metricsJson(sampleResult(), info, ExploreConfig()));
  EXPECT_DOUBLE_EQ(m["time_to_95_s"].as<double>(), 10.0);
  EXPECT_TRUE(m["time_to_99_s"].IsNull());
  EXPECT_DOUBLE_EQ(m["observed_coverage"].as<double>(), 0.96);
  EXPECT_EQ(m["termination_reason"].as<std::string>(), "sim_time_cap");
  EXPECT_EQ(m["collisions"].as<int>(), 1);
}

TEST(ExploreOutput, CoverageCsvHasAHeaderAndARowPerSample) {
  std::istringstream csv(coverageCsv(sampleResult()));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,observed,floor,explored_volume_m3,distance_m,graph_reach");
  EXPECT_EQ(lines[2], "1.00,0.200000,0.100000,6.000,1.500,0.250000");
}

TEST(ExploreOutput, CoverageCsvOfSeveralStoreysHasAColumnPairPerStorey) {
  ExploreResult r = sampleResult();
  for (CoverageSample& s : r.coverage_samples) {
    s.storey_observed = {s.observed, 0.0};
    s.storey_graph_reach = {s.graph_reach, 0.125};
  }
  std::istringstream csv(coverageCsv(r));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(csv, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "t_s,observed,floor,explored_volume_m3,distance_m,graph_reach,observed_storey_0,"
            "graph_reach_storey_0,observed_storey_1,graph_reach_storey_1");
  EXPECT_EQ(lines[2],
            "1.00,0.200000,0.100000,6.000,1.500,0.250000,0.200000,0.250000,0.000000,0.125000");
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gg_atomic_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReplacesAFileLeavingNoTemporary) {
  const std::string path = (dir_ / "a.txt").string();
  writeFileAtomic(path, "first");
  writeFileAtomic(path, std::string("se\0cond", 7));
  EXPECT_EQ(read(path), std::string("se\0cond", 7));
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
}

TEST_F(AtomicFileTest, AFailedWriteNamesThePathAndLeavesTheOldFile) {
  const std::string path = (dir_ / "kept.txt").string();
  writeFileAtomic(path, "complete");
  try {
    commitFileAtomic(path, [](const std::string& tmp) {
      std::ofstream(tmp) << "half";
      return false;  // e.g. a full disk half way through
    });
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(path), "complete");
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
}

TEST_F(AtomicFileTest, AWriterThatThrowsLeavesNothing) {
  const std::string path = (dir_ / "none.txt").string();
  EXPECT_THROW(writeStreamAtomic(path,
                                 [](std::ostream& out) {
                                   out << "partial";
                                   throw std::runtime_error("interrupted");
                                 }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(temporaryPath(path)));
}

TEST_F(AtomicFileTest, AMissingFolderIsAnInputErrorNamingThePath) {
  const std::string path = (dir_ / "missing" / "b.txt").string();
  try {
    writeFileAtomic(path, "x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gg::explore
