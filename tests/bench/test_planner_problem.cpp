// Saved planning problems (problem.yaml) and the planner benchmark's config.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "gg/bench/planner_bench_config.h"
#include "gg/bench/planner_problem.h"
#include "gg/common/error.h"
#include "gg/config/planner_bench_loader.h"

namespace gg::bench {
namespace {

namespace fs = std::filesystem;

PlannerProblem sampleProblem() {
  PlannerProblem p;
  p.world = "two_rooms";
  p.config_file = "configs/explore/x.yaml";
  p.config_hash = 0x623f06ed20b86abfull;
  p.method = "unknown";
  p.seed = 7;
  p.iteration = 12;
  p.sim_time_s = 1.0 / 3.0;  // not exact in decimal: must survive the round trip
  p.sensor = Vec3(1e6 + 0.1, -2.7, 101.35);
  p.yaw = -0.3;
  p.ground_z = 100.6;
  p.bounds = Aabb{Vec3(1e6 - 20, -30, 99), Vec3(1e6 + 20, 30, 104)};
  p.window_half = Vec3(15, 15, 5);
  p.frame_origin = Vec3(1e6, 0, 99);
  p.resolution = 0.3;
  p.seeds = {Vec3(1e6, 0.5, 101.35), Vec3(1e6 + 1.25, 0.75, 101.35)};
  p.carried_vch = {{Vec3(1e6 + 3, 1, 101.35), PointLabel::kUnknown},
                   {Vec3(1e6 - 3, 2, 101.35), PointLabel::kBeyondWindow}};
  p.exploration_direction = Vec2(0.6, -0.8);
  p.viewpoint = Vec3(1e6 + 4, -1, 101.35);
  return p;
}

class ProblemDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gg_problem_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "map.bt") << "x";  // the loader checks that it exists, not its content
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& text) { std::ofstream(dir_ / "problem.yaml") << text; }
  fs::path dir_;
};

TEST_F(ProblemDir, RoundTripKeepsEveryField) {
  const PlannerProblem p = sampleProblem();
  write(plannerProblemYaml(p));
  const PlannerProblem q = config::loadPlannerProblem(dir_.string());
  EXPECT_EQ(q.world, p.world);
  EXPECT_EQ(q.config_file, p.config_file);
  EXPECT_EQ(q.config_hash, p.config_hash);
  EXPECT_EQ(q.method, p.method);
  EXPECT_EQ(q.seed, p.seed);
  EXPECT_EQ(q.iteration, p.iteration);
  EXPECT_EQ(q.sim_time_s, p.sim_time_s);
  EXPECT_EQ(q.sensor, p.sensor);
  EXPECT_EQ(q.yaw, p.yaw);
  EXPECT_EQ(q.ground_z, p.ground_z);
  EXPECT_EQ(q.bounds.min, p.bounds.min);
  EXPECT_EQ(q.bounds.max, p.bounds.max);
  EXPECT_EQ(q.window_half, p.window_half);
  EXPECT_EQ(q.frame_origin, p.frame_origin);
  EXPECT_EQ(q.resolution, p.resolution);
  ASSERT_EQ(q.seeds.size(), p.seeds.size());
  for (std::size_t i = 0; i < p.seeds.size(); ++i) EXPECT_EQ(q.seeds[i], p.seeds[i]);
  ASSERT_EQ(q.carried_vch.size(), p.carried_vch.size());
  for (std::size_t i = 0; i < p.carried_vch.size(); ++i) {
    EXPECT_EQ(q.carried_vch[i].position, p.carried_vch[i].position);
    EXPECT_EQ(q.carried_vch[i].label, p.carried_vch[i].label);
  }
  ASSERT_TRUE(q.exploration_direction && q.viewpoint);
  EXPECT_EQ(*q.exploration_direction, *p.exploration_direction);
  EXPECT_EQ(*q.viewpoint, *p.viewpoint);
  EXPECT_EQ(q.name(), "two_rooms_unknown_s7_it00012");
}

TEST_F(ProblemDir, OptionalPartsMayBeAbsent) {
  PlannerProblem p = sampleProblem();
  p.seeds.clear();
  p.carried_vch.clear();
  p.exploration_direction.reset();
  p.viewpoint.reset();
  write(plannerProblemYaml(p));
  const PlannerProblem q = config::loadPlannerProblem(dir_.string());
  EXPECT_TRUE(q.seeds.empty());
  EXPECT_TRUE(q.carried_vch.empty());
  EXPECT_FALSE(q.exploration_direction);
  EXPECT_FALSE(q.viewpoint);
}

// Replaces the first line starting with `key` in the problem's YAML.
std::string withLine(const std::string& yaml, const std::string& key, const std::string& line) {
  const std::size_t at = yaml.find("\n" + key);
  const std::size_t end = yaml.find('\n', at + 1);
  return yaml.substr(0, at + 1) + line + yaml.substr(end);
}

TEST_F(ProblemDir, BadInputNamesFileAndKey) {
  const std::string yaml = plannerProblemYaml(sampleProblem());
  const struct {
    std::string key, line, expect;
  } cases[] = {
      {"sensor:", "sensor: [1, 2]", "sensor"},
      {"resolution:", "resolution: -0.3", "resolution"},
      {"method:", "method: frontier", "method"},
      {"config_hash:", "config_hash: \"xyz\"", "config_hash"},
      {"yaw:", "yaw: 0\nspeed: 3", "speed: unknown key"},
      {"window_half:", "window_half: [15, 0, 5]", "window_half"},
      {"bounds:", "bounds: {min: [0, 0, 0], max: [0, 1, 1]}", "bounds"},
  };
  for (const auto& c : cases) {
    write(withLine(yaml, c.key, c.line));
    try {
      config::loadPlannerProblem(dir_.string());
      ADD_FAILURE() << "accepted " << c.line;
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("problem.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find(c.expect), std::string::npos) << what;
    }
  }
  std::string bad_label = yaml;
  bad_label.replace(bad_label.find("label: unknown"), 14, "label: frontier");
  write(bad_label);
  EXPECT_THROW(config::loadPlannerProblem(dir_.string()), ConfigError);
  write(yaml);
  fs::remove(dir_ / "map.bt");
  EXPECT_THROW(config::loadPlannerProblem(dir_.string()), InputError);
}

TEST_F(ProblemDir, ProblemsAreFoundSortedBelowARoot) {
  for (const char* name : {"b_it00002", "a_it00009", "b_it00001"}) {
    fs::create_directories(dir_ / "runs" / name);
    std::ofstream(dir_ / "runs" / name / "problem.yaml") << "world: x\n";
  }
  const std::vector<std::string> found = config::findPlannerProblems({dir_.string()});
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(fs::path(found[0]).filename(), "a_it00009");
  EXPECT_EQ(fs::path(found[2]).filename(), "b_it00002");
  // A problem folder itself is one problem.
  EXPECT_EQ(config::findPlannerProblems({(dir_ / "runs" / "a_it00009").string()}).size(), 1u);
  EXPECT_THROW(config::findPlannerProblems({(dir_ / "missing").string()}), InputError);
}

TEST(PlannerBenchConfig, ValidateListsEveryProblem) {
  PlannerBenchConfig c;
  c.explore_configs = {"x.yaml"};
  EXPECT_NO_THROW(c.validate());
  c.planners = {"rrt", "rrt", "rrtstar"};
  c.runs = 0;
  c.time_limit_s = -1;
  try {
    c.validate();
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    for (const char* s : {"'rrt' is listed twice", "'rrtstar'", "runs", "time_limit_s"}) {
      EXPECT_NE(what.find(s), std::string::npos) << what;
    }
  }
}

TEST(PlannerBenchConfig, ShippedConfigsLoad) {
  const PlannerBenchConfig c =
      config::loadPlannerBench(std::string(GG_CONFIGS_DIR) + "/bench/planner_demo.yaml");
  EXPECT_EQ(c.planners.size(), 5u);
  EXPECT_EQ(c.explore_configs.size(), 3u);
  for (const std::string& e : c.explore_configs) EXPECT_TRUE(fs::exists(e)) << e;
}

}  // namespace
}  // namespace gg::bench
