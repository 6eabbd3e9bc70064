// Benchmarks of the foundation: state and motion classification on a map snapshot, and one
// LiDAR scan simulated and inserted on the default world. Build Release (RelWithDebInfo -O2);
// never benchmark Debug builds.
#include <cstdlib>
#include <memory>
#include <random>

#include <benchmark/benchmark.h>

#include "gg/config/world_loader.h"
#include "gg/map/state_classifier.h"
#include "gg/sensor/simulated_lidar.h"
#include "gg/world/reachability.h"

namespace {

using namespace gg;

// The default world with a map made by the LiDAR: 20 scan poses along the start corridor.
struct Snapshot {
  world::GroundTruth truth;
  world::FloorAnalysis floor;
  std::unique_ptr<map::OccupancyMap> map;
  std::unique_ptr<map::StateClassifier> classifier;
  Vec3 sensor;

  Snapshot() {
    // GG_BENCH_WORLD selects another world file; the default world is the reference.
    const char* env = std::getenv("GG_BENCH_WORLD");
    truth = config::loadWorld(env != nullptr
                                  ? std::string(env)
                                  : std::string(GG_CONFIGS_DIR) + "/worlds/indoor_corridors.yaml");
    floor = world::analyzeFloor(truth, map::RobotConfig());
    map = std::make_unique<map::OccupancyMap>(map::MapConfig());
    sensor::SimulatedLidar lidar(truth.grid(), sensor::LidarConfig());
    sensor::Scan scan;
    sensor = Vec3(truth.start().x, truth.start().y, floor.start_ground_z + 0.75);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 20; ++i) {
      // Scan from reachable columns near the start so the map resembles an exploration run.
      for (int tries = 0; tries < 100; ++tries) {
        const Vec3 p = sensor + Vec3(6.0 * u(rng), 6.0 * u(rng), 0.0);
        const auto l = truth.grid().localIndex(p);
        if (l && floor.reachable[floor.index(l->x(), l->y())]) {
          lidar.scan(p, 0.0, scan);
          map->insertScan(scan.points, scan.origin);
          break;
        }
      }
    }
    classifier = std::make_unique<map::StateClassifier>(*map, map::RobotConfig());
  }
  static Snapshot& get() {
    static Snapshot s;
    return s;
  }
};

void BM_ClassifyState(benchmark::State& state) {
  Snapshot& s = Snapshot::get();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::vector<Vec2> xy(1024);
  for (Vec2& p : xy) p = s.sensor.head<2>() + Vec2(u(rng), u(rng));
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec2& p = xy[i++ & 1023];
    benchmark::DoNotOptimize(s.classifier->classifyAt(p.x(), p.y(), s.floor.start_ground_z));
  }
}
BENCHMARK(BM_ClassifyState);

void BM_ClassifyMotion1m(benchmark::State& state) {
  Snapshot& s = Snapshot::get();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-8.0, 8.0), a(0.0, 6.283185307179586);
  std::vector<std::pair<Vec3, Vec3>> motions(1024);
  for (auto& m : motions) {
    const double t = a(rng);
    m.first = s.sensor + Vec3(u(rng), u(rng), 0.0);
    m.second = m.first + Vec3(std::cos(t), std::sin(t), 0.0);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& m = motions[i++ & 1023];
    benchmark::DoNotOptimize(s.classifier->classifyMotion(m.first, m.second));
  }
}
BENCHMARK(BM_ClassifyMotion1m);

void BM_ScanSimulate(benchmark::State& state) {
  Snapshot& s = Snapshot::get();
  sensor::SimulatedLidar lidar(s.truth.grid(), sensor::LidarConfig());
  sensor::Scan scan;
  for (auto _ : state) {
    lidar.scan(s.sensor, 0.0, scan);
    benchmark::DoNotOptimize(scan.points.data());
  }
}
BENCHMARK(BM_ScanSimulate)->Unit(benchmark::kMillisecond);

void BM_ScanSimulateAndInsert(benchmark::State& state) {
  Snapshot& s = Snapshot::get();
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
