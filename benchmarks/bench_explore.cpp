// The exploration loop's speed: simulated seconds per wall second over the first minute of an
// exploration (railing room, and the default world), one planning thread, and the loop's
// phases as counters (median per iteration). Run a Release (-O2) build:
//   build/benchmarks/bench_explore --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <algorithm>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "gg/config/explore_loader.h"
#include "gg/explore/explorer.h"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// state.range(0): 0 railing room, 1 indoor corridors (the default world), 2 the garage; range(1):
// gain (0 graph, 1 unknown). 60 s of simulated time from the start (the garage 200 s: by then
// the robot climbs its first ramp, where the terrain evidence is busiest), shadow gain on.
void BM_Explore(benchmark::State& state) {
  const char* const worlds[] = {"railing_room", "indoor_corridors", "garage"};
  const std::string file =
      std::string(GG_CONFIGS_DIR) + "/explore/" + worlds[state.range(0)] + ".yaml";
  gg::config::ExploreFile f = gg::config::loadExploreFile(file);
  f.config.gain.method =
      state.range(1) == 0 ? gg::gain::GainMethod::kGraph : gg::gain::GainMethod::kUnknown;
  f.config.loop.max_sim_time_s = state.range(0) == 2 ? 200.0 : 60.0;
  f.config.shadow_gain = true;
  const gg::world::GroundTruth truth = gg::config::loadWorld(f.world, f.overrides);
  double sim = 0.0, wall = 0.0;
  std::vector<double> scan, tree, gain, final_gain, shadow;
  for (auto _ : state) {
    state.PauseTiming();
    gg::explore::Explorer explorer(truth, f.config);  // floor analysis: not the loop's cost
    state.ResumeTiming();
    const gg::explore::ExploreResult r = explorer.run();
    sim += r.sim_time_s;
    wall += r.wall_s;
    for (const gg::explore::IterationRecord& it : r.iterations) {
      if (it.stage != gg::explore::Stage::kLocal) continue;
      scan.push_back(it.wall.scan_ms);
      tree.push_back(it.wall.tree_ms);
      gain.push_back(it.wall.hull_ms + it.wall.gain_ms);
      final_gain.push_back(it.wall.final_gain_ms);
      shadow.push_back(it.wall.shadow_gain_ms);
    }
  }
  state.counters["sim_speed"] = wall > 0.0 ? sim / wall : 0.0;
  state.counters["scan_ms"] = median(scan);
  state.counters["tree_ms"] = median(tree);
  state.counters["rankings_ms"] = median(gain);
  state.counters["final_gain_ms"] = median(final_gain);
  state.counters["shadow_gain_ms"] = median(shadow);
}
BENCHMARK(BM_Explore)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
