// The campaign runner's process pool, run records and resumption, with a stand-in executable
// (a shell script) whose every ending is chosen by the run's seed: the runner's part is what it
// does with exit codes, signals, time limits and metrics files, not the exploration itself.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "gg/bench/campaign_runner.h"
#include "gg/bench/spawn_process.h"
#include "gg/common/error.h"

namespace gg::bench {
namespace {

namespace fs = std::filesystem;

// `explore --config C --gain M --seed S --out DIR ...`: seed 1 explores out, 2 hits the sim-time
// cap, 3 exits 2 (bad input), 4 crashes by a signal, 5 outlives the wall-clock limit, 6 exits 0
// without metrics.
constexpr const char* kStandIn = R"(#!/bin/sh
seed=0; out=
while [ $# -gt 0 ]; do
  case "$1" in --seed) seed=$2; shift ;; --out) out=$2; shift ;; esac
  shift
done
echo "args seed=$seed"
metrics() {
  printf '{"completed": %s, "termination_reason": "%s", "sim_time_s": 9.5}\n' "$1" "$2" \
    > "$out/metrics.json"
}
case "$seed" in
  1) metrics true no_candidates ;;
  2) metrics true sim_time_cap ;;
  3) echo "bad input" >&2; exit 2 ;;
  4) kill -SEGV $$ ;;
  5) trap 'metrics false interrupted; exit 130' TERM; while :; do sleep 0.05; done ;;
  6) ;;
esac
exit 0
)";

class CampaignRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gg_runner_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    exe_ = (dir_ / "stand_in.sh").string();
    std::ofstream(exe_) << kStandIn;
    fs::permissions(exe_, fs::perms::owner_all);
    campaign_.configs = {(dir_ / "room.yaml").string()};
    campaign_.methods = {"graph"};
    // Long enough for a shell script on a loaded machine; seed 5 never ends by itself.
    campaign_.timeout_s = 3.0;
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunRecord record(int seed) const {
    const std::optional<RunRecord> r = readRunRecord(
        (dir_ / "out" / "runs" / "room" / ("graph_s" + std::to_string(seed))).string());
    EXPECT_TRUE(r.has_value()) << "seed " << seed;
    return r.value_or(RunRecord{});
  }

  fs::path dir_;
  std::string exe_;
  Campaign campaign_;
};

TEST_F(CampaignRunnerTest, EachEndingIsRecordedWithItsStatus) {
  campaign_.seeds = {1, 2, 3, 4, 5, 6};
  CampaignRunner runner(campaign_, (dir_ / "out").string(), exe_);
  std::atomic<int> stop{0};
  std::vector<std::string> lines;
  const CampaignSummary s =
      runner.run(2, Shard{}, stop, [&](const std::string& l) { lines.push_back(l); });
  EXPECT_EQ(s.owned, 6);
  EXPECT_EQ(s.ran, 6);
  EXPECT_EQ(s.skipped, 0);
  EXPECT_EQ(s.failed, 4);
  EXPECT_FALSE(s.interrupted);
  EXPECT_EQ(lines.size(), 6u);
  EXPECT_EQ(record(1).status, RunStatus::kExact);
  EXPECT_EQ(record(2).status, RunStatus::kApproximate);
  EXPECT_EQ(record(3).status, RunStatus::kInvalidStart);
  EXPECT_EQ(record(3).exit_code, 2);
  EXPECT_EQ(record(4).status, RunStatus::kCrash);
  EXPECT_EQ(record(4).signal, SIGSEGV);
  EXPECT_EQ(record(5).status, RunStatus::kTimeout);
  EXPECT_EQ(record(6).status, RunStatus::kCrash);  // exit 0 but no metrics
  // The run's output went to its log.
  std::ifstream log(dir_ / "out" / "runs" / "room" / "graph_s3" / "explore.log");
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("args seed=3"), std::string::npos);
  EXPECT_NE(text.str().find("bad input"), std::string::npos);
}

TEST_F(CampaignRunnerTest, ARecordedRunIsSkippedAndAShardRunsOnlyItsOwn) {
  campaign_.seeds = {1, 2, 6};
  std::atomic<int> stop{0};
  CampaignRunner runner(campaign_, (dir_ / "out").string(), exe_);
  const CampaignSummary first = runner.run(1, Shard::parse("2/2"), stop, nullptr);
  EXPECT_EQ(first.owned, 1);  // runs 0, 1, 2: shard 2 of 2 owns run 1 (seed 2)
  EXPECT_EQ(first.ran, 1);
  EXPECT_FALSE(readRunRecord((dir_ / "out" / "runs" / "room" / "graph_s1").string()));
  EXPECT_EQ(record(2).status, RunStatus::kApproximate);
  const CampaignSummary all = runner.run(2, Shard{}, stop, nullptr);
  EXPECT_EQ(all.owned, 3);
  EXPECT_EQ(all.skipped, 1);
  EXPECT_EQ(all.ran, 2);
}

TEST_F(CampaignRunnerTest, AStopBeforeTheStartRunsNothingAndRecordsNothing) {
  campaign_.seeds = {1, 2};
  std::atomic<int> stop{1};
  CampaignRunner runner(campaign_, (dir_ / "out").string(), exe_);
  const CampaignSummary s = runner.run(2, Shard{}, stop, nullptr);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.ran, 0);
  EXPECT_FALSE(readRunRecord((dir_ / "out" / "runs" / "room" / "graph_s1").string()));
}

TEST_F(CampaignRunnerTest, RunRecordsRoundTripAndACorruptOneIsAnInputError) {
  const std::string run = (dir_ / "run").string();
  fs::create_directories(run);
  EXPECT_FALSE(readRunRecord(run).has_value());
  RunRecord r;
  r.status = RunStatus::kTimeout;
  r.exit_code = -1;
  r.signal = 15;
  r.wall_s = 1.25;
  r.max_rss_mb = 80.5;
  writeRunRecord(run, r);
  const std::optional<RunRecord> back = readRunRecord(run);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->status, r.status);
  EXPECT_EQ(back->exit_code, r.exit_code);
  EXPECT_EQ(back->signal, r.signal);
  EXPECT_DOUBLE_EQ(back->wall_s, r.wall_s);
  EXPECT_DOUBLE_EQ(back->max_rss_mb, r.max_rss_mb);
  EXPECT_FALSE(fs::exists(fs::path(run) / "status.yaml.tmp"));
  std::ofstream(fs::path(run) / "status.yaml") << "status: finished-ish\n";
  try {
    readRunRecord(run);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("status.yaml"), std::string::npos) << e.what();
  }
}

TEST_F(CampaignRunnerTest, SpawnProcessSendsBothStreamsToTheLog) {
  const std::string log = (dir_ / "log.txt").string();
  const pid_t pid = spawnProcess({"/bin/sh", "-c", "echo out; echo err >&2; exit 7"}, log);
  ASSERT_GT(pid, 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
  std::ifstream f(log);
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
}

TEST_F(CampaignRunnerTest, SpawnProcessOfAMissingProgramFails) {
  const pid_t pid = spawnProcess({(dir_ / "no_such_program").string()}, (dir_ / "l").string());
  EXPECT_EQ(pid, -1);
  if (pid > 0) waitpid(pid, nullptr, 0);
}

}  // namespace
}  // namespace gg::bench
