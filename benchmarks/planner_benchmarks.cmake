add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE gg_bench_scenarios gg::planners benchmark::benchmark)
gg_set_target_properties(bench_planner)
if(GG_BUILD_TESTS)
  add_test(NAME bench_planner_smoke
           COMMAND bench_planner --benchmark_min_time=0.01 --benchmark_filter=Split)
  set_tests_properties(bench_planner_smoke PROPERTIES LABELS smoke TIMEOUT 300)
endif()
