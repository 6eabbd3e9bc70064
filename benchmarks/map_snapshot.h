#ifndef GG_BENCHMARKS_MAP_SNAPSHOT_H_
#define GG_BENCHMARKS_MAP_SNAPSHOT_H_

#include <memory>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "gg/common/types.h"
#include "gg/map/occupancy_map.h"
#include "gg/map/state_classifier.h"
#include "gg/world/ground_truth.h"
#include "gg/world/reachability.h"

namespace gg::bench {

/// The benchmarks' common scenario: the default world (or the file named by GG_BENCH_WORLD)
/// and a robot map made by the simulated LiDAR from 20 reachable poses within 6 m of the start,
/// with the robot's footprint knowledge at each pose. Built once per process (deterministic).
struct MapSnapshot {
  world::GroundTruth truth;
  world::FloorAnalysis floor;
  std::unique_ptr<map::OccupancyMap> map;
  std::unique_ptr<map::StateClassifier> classifier;
  Vec3 sensor = Vec3::Zero();  ///< The start's sensor position.

  static const MapSnapshot& get();

  /// `n` deterministic 1 m motions (sensor positions) starting within 8 m of the start, in
  /// random directions: the motion-classification workload of the benchmarks.
  std::vector<std::pair<Vec3, Vec3>> motions1m(std::size_t n) const;

 private:
  MapSnapshot();
};

/// The motion-classification workload (1 m motions on the snapshot), registered both as a
/// foundation benchmark and as the classification share of the planner's cost split.
inline void classifyMotionLoop(benchmark::State& state) {
  const MapSnapshot& s = MapSnapshot::get();
  const auto motions = s.motions1m(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& m = motions[i++ & 1023];
    benchmark::DoNotOptimize(s.classifier->classifyMotion(m.first, m.second));
  }
}

}  // namespace gg::bench

#endif  // GG_BENCHMARKS_MAP_SNAPSHOT_H_
