// Graph Gain (fast and naive) and DSVP's Unknown Gain for the same 300 viewpoints on the same
// map snapshot: the default world mapped by the foundation's LiDAR (bench::MapSnapshot), and an
// RRT grown on that map with the foundation's classifier, whose failures make the hull. Build
// RelWithDebInfo or Release; never benchmark Debug builds. Ratios: run with
//   bench_gain --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// and divide the medians.
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "gain/naive_graph_gain.h"
#include "map_snapshot.h"
#include <benchmark/benchmark.h>

#include "gg/gain/exploration_ranker.h"
#include "gg/gain/graph_gain.h"
#include "gg/gain/unknown_gain.h"
#include "gg/hull/hull_builder.h"

namespace {

using namespace gg;

constexpr std::size_t kViewpoints = 300;
constexpr double kSpacing = 0.3;

// DSVP's local stage on the snapshot: 0.8 m extensions (indoor kExtensionRange), failures
// recorded with the classifier's label, beyond the +-15 m window as beyond-window failures.
// The snapshot observes only ~8 m around the start, so 80 % of the samples fall in that disc
// (the rest in DSVP's whole disc), and the minimum extension and node spacing are 0.3 m (DSVP
// indoor: 0.6 m), so that the ~115 m^2 of observed free floor hold 300 nodes.
struct GainScenario {
  ExplorationTree tree;
  hull::LabeledPolygon hull;
  std::vector<Vec3> viewpoints;
  Aabb window;
  bool identical = true;  // fast == naive on every viewpoint (checked once)

  static const GainScenario& get() {
    static const GainScenario s;
    return s;
  }

 private:
  GainScenario() {
    const bench::MapSnapshot& snap = bench::MapSnapshot::get();
    const Vec3 root = snap.sensor;
    window.min = root - Vec3(15, 15, 5);
    window.max = root + Vec3(15, 15, 5);
    tree.nodes.push_back({root, -1, 0.0});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double disc = 15.0 * std::sqrt(2.0);
    for (int attempt = 0; attempt < 200000 && tree.nodes.size() < kViewpoints; ++attempt) {
      const double radius = u(rng) < 0.6 ? 8.0 : disc;  // u < 0.6 with probability 0.8
      const Vec3 q = root + Vec3(radius * u(rng), radius * u(rng), 0.0);
      if ((q - root).head<2>().norm() > radius) continue;
      std::size_t near = 0;
      double best = 1e18;
      for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
        const double d = (tree.nodes[i].position - q).head<2>().squaredNorm();
        if (d < best) {
          best = d;
          near = i;
        }
      }
      const Vec3 from = tree.nodes[near].position;
      Vec3 dir = q - from;
      dir.z() = 0.0;
      if (dir.norm() < kSpacing) continue;  // DSVP's minimum extension
      const Vec3 to = from + dir * std::min(1.0, 0.8 / dir.norm());
      const int parent = static_cast<int>(near);
      if (std::abs(to.x() - root.x()) > 15.0 || std::abs(to.y() - root.y()) > 15.0) {
        tree.failures.push_back({to, PointLabel::kBeyondWindow, parent, 1.0});
        continue;
      }
      bool crowded = false;
      for (const TreeNode& n : tree.nodes) crowded |= (n.position - to).head<2>().norm() < kSpacing;
      if (crowded) continue;
      const map::MotionResult m = snap.classifier->classifyMotion(from, to);
      if (m.state == map::StateClass::kFree) {
        // The node is the motion's end on the terrain (the last valid sample).
        tree.nodes.push_back(
            {m.last_valid, parent, tree.nodes[near].cost_from_root + (to - from).norm()});
        tree.edges.emplace_back(parent, static_cast<int>(tree.nodes.size() - 1));
      } else {
        const PointLabel l = m.state == map::StateClass::kUnknown ? PointLabel::kUnknown
                             : m.state == map::StateClass::kOutsideWindow
                                 ? PointLabel::kBeyondWindow
                                 : PointLabel::kOccupied;
        tree.failures.push_back({m.failure_point, l, parent, m.fraction});
      }
    }
    hull = hull::buildHull(tree, hull::HullConfig());
    for (const TreeNode& n : tree.nodes) viewpoints.push_back(n.position);
  }
};

gain::GainConfig graphConfig(double cell) {
  gain::GainConfig c;
  c.cell_size_m = cell;  // 0: the map resolution (0.3 m)
  return c;
}

void report(benchmark::State& state, const std::vector<gain::GainValue>& g) {
  double total = 0.0;
  int positive = 0;
  for (const gain::GainValue& v : g) {
    total += v.volume_m3;
    positive += v.volume_m3 > 0.0 ? 1 : 0;
  }
  const GainScenario& s = GainScenario::get();
  state.counters["viewpoints"] = static_cast<double>(g.size());
  state.counters["nodes"] = static_cast<double>(s.tree.nodes.size());
  state.counters["positive"] = positive;
  state.counters["total_m3"] = total;
  state.counters["hull_vertices"] = static_cast<double>(s.hull.size());
  state.counters["failures"] = static_cast<double>(s.tree.failures.size());
}

// Times prepare() plus evaluate() of every viewpoint per iteration: the same loop for every
// volumetric gain, through the one GainEvaluator interface.
std::vector<gain::GainValue> timeEvaluator(benchmark::State& state, gain::GainEvaluator& g,
                                           const gain::GainContext& ctx,
                                           const std::vector<Vec3>& viewpoints) {
  std::vector<gain::GainValue> out(viewpoints.size());
  for (auto _ : state) {
    g.prepare(ctx);
    for (std::size_t i = 0; i < viewpoints.size(); ++i) out[i] = g.evaluate(viewpoints[i]);
    benchmark::DoNotOptimize(out.data());
  }
  return out;
}

// prepare() (raster) plus all 300 viewpoints, per iteration.
void BM_GraphGainFast(benchmark::State& state) {
  const GainScenario& s = GainScenario::get();
  gain::GainConfig c = graphConfig(state.range(0) / 1000.0);
  c.crossing_rule = static_cast<gain::CrossingRule>(state.range(1));
  gain::GraphGain g(c, bench::MapSnapshot::get().map->resolution());
  gain::GainContext ctx;
  ctx.hull = &s.hull;
  ctx.window = s.window;
  const std::vector<gain::GainValue> out = timeEvaluator(state, g, ctx, s.viewpoints);
  // The same viewpoints through the oracle, once: the benchmark refuses to report a fast path
  // that is not identical.
  for (std::size_t i = 0; i < s.viewpoints.size(); ++i) {
    const gain::GainValue n = gain::test::naiveGraphGain(
        s.hull, s.viewpoints[i], c, bench::MapSnapshot::get().map->resolution(), s.window);
    if (n != out[i]) state.SkipWithError("fast and naive Graph Gain differ");
  }
  report(state, out);
}
BENCHMARK(BM_GraphGainFast)
    ->ArgNames({"cell_mm", "rule"})
    ->Args({250, 0})
    ->Args({300, 0})
    ->Args({250, 1})
    ->Args({250, 2})
    ->Unit(benchmark::kMillisecond);

void BM_GraphGainNaive(benchmark::State& state) {
  const GainScenario& s = GainScenario::get();
  const gain::GainConfig c = graphConfig(state.range(0) / 1000.0);
  const double res = bench::MapSnapshot::get().map->resolution();
  std::vector<gain::GainValue> out(s.viewpoints.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < s.viewpoints.size(); ++i) {
      out[i] = gain::test::naiveGraphGain(s.hull, s.viewpoints[i], c, res, s.window);
    }
    benchmark::DoNotOptimize(out.data());
  }
  report(state, out);
}
BENCHMARK(BM_GraphGainNaive)
    ->ArgNames({"cell_mm"})
    ->Arg(250)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond);

void BM_UnknownGain(benchmark::State& state) {
  const GainScenario& s = GainScenario::get();
  gain::GainConfig c;
  c.method = gain::GainMethod::kUnknown;
  gain::UnknownGain g(*bench::MapSnapshot::get().map, c);
  gain::GainContext ctx;
  ctx.window = s.window;
  const std::vector<gain::GainValue> out = timeEvaluator(state, g, ctx, s.viewpoints);
  report(state, out);
}
BENCHMARK(BM_UnknownGain)->Unit(benchmark::kMillisecond);

// The whole ranking of the tree (hull + gains + DSVP's exploration gain) per method.
void BM_Rank(benchmark::State& state) {
  const GainScenario& s = GainScenario::get();
  gain::GainConfig c;
  c.method = static_cast<gain::GainMethod>(state.range(0));
  gain::ExplorationRanker ranker(*bench::MapSnapshot::get().map, c);
  gain::RankingResult r;
  for (auto _ : state) {
    r = ranker.rank(s.tree);
    benchmark::DoNotOptimize(r.best);
  }
  state.counters["hull_ms"] = r.timings.hull_ms;
  state.counters["gain_ms"] = r.timings.gain_ms;
  state.counters["score_ms"] = r.timings.score_ms;
  state.counters["best"] = r.best;
}
BENCHMARK(BM_Rank)->ArgNames({"unknown"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
