# Benchmarks of the OMPL-free hull and gain modules. Included from benchmarks/CMakeLists.txt.

# bench_hull: the hull for 500 / 2,000 / 8,000 RRT-like points. It shares the RRT point-set
# generator with the tests (tests/support/rrt_point_sets.h).
gg_add_benchmark(bench_hull SOURCES bench_hull.cpp DEPS gg::hull SMOKE_FILTER /500$)

# bench_gain: Graph Gain fast and naive, and Unknown Gain, for the same 300 viewpoints on the
# default world's LiDAR map snapshot; the naive oracle comes from tests/gain.
gg_add_benchmark(bench_gain SOURCES bench_gain.cpp DEPS gg::gain gg_bench_scenarios
                 SMOKE_FILTER "GraphGainFast/cell_mm:250/rule:0|UnknownGain")
