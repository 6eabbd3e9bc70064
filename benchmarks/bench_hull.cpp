// Hull benchmarks on RRT-like V_ch point sets in rooms-and-corridors worlds (build RelWithDebInfo
// or Release; never benchmark Debug builds).
//
//   build/benchmarks/bench_hull --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Sizes are the number of V_ch points (tree nodes + failure records). BM_BuildHull runs the
// production pipeline (0.5 m down-sampling); the others skip down-sampling so that the
// triangulation sees about as many sites as points.

#include <cstddef>
#include <map>
#include <random>
#include <vector>

#include "support/rrt_point_sets.h"
#include <benchmark/benchmark.h>

#include "gg/hull/chi_shape.h"
#include "gg/hull/delaunay_2d.h"
#include "gg/hull/hull_builder.h"

namespace {

using gg::hull::HullConfig;
using gg::hull::HullPoint;

// One fixed point set per size: a world whose area grows with the size, so that 0.5 m cells keep
// a realistic fraction of the points.
const std::vector<HullPoint>& pointSet(std::size_t n) {
  static std::map<std::size_t, std::vector<HullPoint>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    std::mt19937 rng(static_cast<unsigned>(n));
    const int rooms = n <= 500 ? 2 : (n <= 2000 ? 4 : 8);
    const gg::test::RoomWorld w = gg::test::makeRoomWorld(rng, rooms, rooms);
    it = cache.emplace(n, gg::hull::collectHullPoints(gg::test::growRrt(w, n, rng))).first;
  }
  return it->second;
}

HullConfig noDownsampling() {
  HullConfig c;
  c.downsample_cell = 0.0;
  return c;
}

void BM_BuildHull(benchmark::State& state) {
  const auto& points = pointSet(static_cast<std::size_t>(state.range(0)));
  const HullConfig config;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const gg::hull::LabeledPolygon p = gg::hull::buildHull(points, config);
    vertices = p.size();
    benchmark::DoNotOptimize(p.vertices.data());
  }
  state.counters["sites"] = static_cast<double>(
      gg::hull::snapSites(gg::hull::downsample(points, config), config.label_precedence)
          .points.size());
  state.counters["ring"] = static_cast<double>(vertices);
}

void BM_BuildHullAllPoints(benchmark::State& state) {
  const auto& points = pointSet(static_cast<std::size_t>(state.range(0)));
  const HullConfig config = noDownsampling();
  std::size_t vertices = 0;
  for (auto _ : state) {
    const gg::hull::LabeledPolygon p = gg::hull::buildHull(points, config);
    vertices = p.size();
    benchmark::DoNotOptimize(p.vertices.data());
  }
  state.counters["sites"] =
      static_cast<double>(gg::hull::snapSites(points, config.label_precedence).points.size());
  state.counters["ring"] = static_cast<double>(vertices);
}

// The sweep (delaunay) and its reference, Boost.Polygon's Voronoi dual, on the same sites.
template <gg::hull::Triangulation (*Triangulate)(const std::vector<gg::hull::SitePoint>&)>
void BM_DelaunayBy(benchmark::State& state) {
  const auto& points = pointSet(static_cast<std::size_t>(state.range(0)));
  const auto sites = gg::hull::snapSites(points, HullConfig().label_precedence);
  for (auto _ : state) {
    const gg::hull::Triangulation dt = Triangulate(sites.points);
    benchmark::DoNotOptimize(dt.triangles.data());
  }
  state.counters["sites"] = static_cast<double>(sites.points.size());
}

void BM_ChiShape(benchmark::State& state) {
  const auto& points = pointSet(static_cast<std::size_t>(state.range(0)));
  const auto sites = gg::hull::snapSites(points, HullConfig().label_precedence);
  const gg::hull::Triangulation dt = gg::hull::delaunay(sites.points);
  for (auto _ : state) {
    const std::vector<int> ring = gg::hull::chiShape(dt, 1.2);
    benchmark::DoNotOptimize(ring.data());
  }
}

// Every hull benchmark at the same input sizes.
void hullSizes(benchmark::internal::Benchmark* b) {
  b->Arg(500)->Arg(2000)->Arg(8000)->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_BuildHull)->Apply(hullSizes);
BENCHMARK(BM_BuildHullAllPoints)->Apply(hullSizes);
BENCHMARK_TEMPLATE(BM_DelaunayBy, gg::hull::delaunay)->Name("BM_Delaunay")->Apply(hullSizes);
BENCHMARK_TEMPLATE(BM_DelaunayBy, gg::hull::delaunayVoronoi)
    ->Name("BM_DelaunayVoronoi")
    ->Apply(hullSizes);
BENCHMARK(BM_ChiShape)->Apply(hullSizes);

BENCHMARK_MAIN();
