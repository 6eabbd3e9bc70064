// Benchmarks of the foundation: state and motion classification on a map snapshot, one LiDAR
// scan simulated and inserted on the default world, scan insertion along a drive, and the ground
// truth's floor analysis. Build
// Release (RelWithDebInfo -O2); never benchmark Debug builds.
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "map_snapshot.h"
#include <benchmark/benchmark.h>

#include "gg/config/world_loader.h"
#include "gg/map/state_classifier.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/reachability.h"
#include "gg/world/world_builder.h"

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

// A realistic scan sequence: 30 s of a slow drive from the start (5 scans per second, 0.1 m per
// scan, a random walk on reachable floor), simulated once per process.
const std::vector<sensor::Scan>& driveScans() {
  static const std::vector<sensor::Scan> scans = [] {
    const bench::MapSnapshot& s = bench::MapSnapshot::get();
    sensor::SimulatedLidar lidar(s.truth.grid(), sensor::LidarConfig());
    std::vector<sensor::Scan> out(150);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> turn(-0.3, 0.3);
    Vec3 p = s.sensor;
    double yaw = s.truth.start().yaw;
    for (sensor::Scan& scan : out) {
      lidar.scan(p, yaw, scan);
      for (int tries = 0; tries < 50; ++tries) {
        const Vec3 q = p + 0.1 * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
        const auto l = s.truth.grid().localIndex(q);
        if (l && s.floor.reachable[s.floor.index(l->x(), l->y())]) {
          p = q;
          break;
        }
        yaw += 1.0;  // blocked: turn away and try again
      }
      yaw += turn(rng);
    }
    return out;
  }();
  return scans;
}

// Reports the time per inserted scan next to the time per iteration.
void countScans(benchmark::State& state, std::size_t scans_per_iteration) {
  state.counters["per_scan"] = benchmark::Counter(
      static_cast<double>(scans_per_iteration),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// range(0): OctoMap's insertPointCloud, the reference (0), or the exact fast path (1), inserting
// the drive's scans into a fresh map without the inner update, as the exploration loop does.
void BM_InsertScan(benchmark::State& state) {
  const std::vector<sensor::Scan>& scans = driveScans();
  for (auto _ : state) {
    map::OccupancyMap m{map::MapConfig()};
    m.setFastInsert(state.range(0) != 0);
    for (const sensor::Scan& scan : scans) m.insertScan(scan.points, scan.origin, false);
    benchmark::DoNotOptimize(m.octree()->size());
  }
  countScans(state, scans.size());
}
BENCHMARK(BM_InsertScan)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// As BM_InsertScan, into the map that the drive has already made: the scans of a robot in
// explored space, where most of every scan's voxels are already clamped.
void BM_InsertScanKnownSpace(benchmark::State& state) {
  const std::vector<sensor::Scan>& scans = driveScans();
  map::OccupancyMap m{map::MapConfig()};
  m.setFastInsert(state.range(0) != 0);
  for (const sensor::Scan& scan : scans) m.insertScan(scan.points, scan.origin, false);
  std::size_t i = 0;
  for (auto _ : state) {
    const sensor::Scan& scan = scans[i++ % scans.size()];
    m.insertScan(scan.points, scan.origin, false);
  }
}
BENCHMARK(BM_InsertScanKnownSpace)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The inner-node refresh after the ten scans between two plans, in the map that the drive has
// made: range(0) OctoMap's whole-tree updateInnerOccupancy() (the reference), range(1)
// OccupancyMap::updateInner(), which refreshes only the ancestors of the written voxels.
void BM_UpdateInnerAfterTenScans(benchmark::State& state) {
  const std::vector<sensor::Scan>& scans = driveScans();
  map::OccupancyMap m{map::MapConfig()};
  for (const sensor::Scan& scan : scans) m.insertScan(scan.points, scan.origin, false);
  m.updateInner();
  std::size_t i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    for (int k = 0; k < 10; ++k) {
      const sensor::Scan& scan = scans[i++ % scans.size()];
      m.insertScan(scan.points, scan.origin, false);
    }
    state.ResumeTiming();
    if (state.range(0) == 0) {
      m.octree()->updateInnerOccupancy();
    } else {
      m.updateInner();
    }
  }
  state.counters["nodes"] = static_cast<double>(m.octree()->size());
}
BENCHMARK(BM_UpdateInnerAfterTenScans)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// range(0): the default world (0, one storey, 742598 cells) or the three-deck garage (1, 292159
// cells in three storeys): the fill over floor cells, the storey split and the picture classes.
void BM_AnalyzeFloor(benchmark::State& state) {
  static const world::GroundTruth worlds[2] = {
      world::buildWorld(
          config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/indoor_corridors.yaml")),
      world::buildWorld(
          config::loadWorldSpec(std::string(GG_CONFIGS_DIR) + "/worlds/garage.yaml"))};
  const world::GroundTruth& truth = worlds[state.range(0)];
  const map::RobotConfig robot;
  for (auto _ : state) benchmark::DoNotOptimize(world::analyzeFloor(truth, robot).cells.size());
}
BENCHMARK(BM_AnalyzeFloor)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
