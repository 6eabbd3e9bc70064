// Benchmarks of the foundation: state and motion classification on a map snapshot, and one
// LiDAR scan simulated and inserted on the default world. Build Release (RelWithDebInfo -O2);
// never benchmark Debug builds.
#include <memory>
#include <random>

#include "map_snapshot.h"
#include <benchmark/benchmark.h>

#include "gg/map/state_classifier.h"
#include "gg/sensor/simulated_lidar.h"

namespace {

using namespace gg;

// range(0): the classifier's exact fast paths (voxel broad phase before FCL, per-motion memo)
// off (0) or on (1), side by side.
void BM_ClassifyState(benchmark::State& state) {
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  s.classifier->setFastPaths(state.range(0) != 0);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Vec2> xy(1024);
  for (Vec2& p : xy) p = s.sensor.head<2>() + Vec2(u(rng), u(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec2& p = xy[i++ & 1023];
    benchmark::DoNotOptimize(s.classifier->classifyAt(p.x(), p.y(), s.floor.start_ground_z));
  }
  s.classifier->setFastPaths(true);
}
BENCHMARK(BM_ClassifyState)->Arg(0)->Arg(1);

void BM_ClassifyMotion1m(benchmark::State& state) {
  bench::MapSnapshot::get().classifier->setFastPaths(state.range(0) != 0);
  bench::classifyMotionLoop(state);
  bench::MapSnapshot::get().classifier->setFastPaths(true);
}
BENCHMARK(BM_ClassifyMotion1m)->Arg(0)->Arg(1);

void BM_ScanSimulate(benchmark::State& state) {
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  sensor::SimulatedLidar lidar(s.truth.grid(), sensor::LidarConfig());
  sensor::Scan scan;
  for (auto _ : state) {
    lidar.scan(s.sensor, 0.0, scan);
    benchmark::DoNotOptimize(scan.points.data());
  }
}
BENCHMARK(BM_ScanSimulate)->Unit(benchmark::kMillisecond);

void BM_ScanSimulateAndInsert(benchmark::State& state) {
  const bench::MapSnapshot& s = bench::MapSnapshot::get();
  sensor::SimulatedLidar lidar(s.truth.grid(), sensor::LidarConfig());
  sensor::Scan scan;
  map::OccupancyMap m{map::MapConfig()};
  for (auto _ : state) {
    lidar.scan(s.sensor, 0.0, scan);
    m.insertScan(scan.points, scan.origin);
  }
}
BENCHMARK(BM_ScanSimulateAndInsert)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
