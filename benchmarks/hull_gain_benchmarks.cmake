# Benchmarks of the OMPL-free hull and gain modules. Included from benchmarks/CMakeLists.txt.

# bench_hull: the hull for 500 / 2,000 / 8,000 RRT-like points. It shares the RRT point-set
# generator with the tests (tests/support/rrt_point_sets.h).
add_executable(bench_hull bench_hull.cpp)
target_link_libraries(bench_hull PRIVATE gg::hull benchmark::benchmark)
target_include_directories(bench_hull PRIVATE "${PROJECT_SOURCE_DIR}/tests")
gg_set_target_properties(bench_hull)
if(GG_BUILD_TESTS)
  add_test(NAME bench_hull_smoke
           COMMAND bench_hull --benchmark_min_time=0.01 --benchmark_filter=/500$)
  set_tests_properties(bench_hull_smoke PROPERTIES LABELS smoke TIMEOUT 300)
endif()

# --- gain module below (owned by the gain engineer) ---

# bench_gain: Graph Gain fast and naive, and Unknown Gain, for the same 300 viewpoints on the
# default world's LiDAR map snapshot; the naive oracle comes from tests/gain.
add_executable(bench_gain bench_gain.cpp)
target_link_libraries(bench_gain PRIVATE gg::gain gg_bench_scenarios benchmark::benchmark)
target_include_directories(bench_gain PRIVATE "${PROJECT_SOURCE_DIR}/tests")
gg_set_target_properties(bench_gain)
if(GG_BUILD_TESTS)
  add_test(NAME bench_gain_smoke
           COMMAND bench_gain --benchmark_min_time=0.01
                   --benchmark_filter=GraphGainFast/cell_mm:250/rule:0|UnknownGain)
  set_tests_properties(bench_gain_smoke PROPERTIES LABELS smoke TIMEOUT 300)
endif()
