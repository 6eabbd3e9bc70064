find_package(benchmark REQUIRED)

# The shared benchmark scenario: the default world and a LiDAR-made map snapshot.
add_library(gg_bench_scenarios STATIC map_snapshot.cpp)
target_link_libraries(gg_bench_scenarios PUBLIC gg::config gg::sensor benchmark::benchmark)
target_include_directories(gg_bench_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gg_bench_scenarios PRIVATE
                           GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
gg_set_target_properties(gg_bench_scenarios)

add_executable(bench_foundation bench_foundation.cpp)
target_link_libraries(bench_foundation PRIVATE gg_bench_scenarios benchmark::benchmark)
gg_set_target_properties(bench_foundation)

# A smoke run keeps the benchmarks compiling and running; it measures nothing.
if(GG_BUILD_TESTS)
  add_test(NAME bench_foundation_smoke
           COMMAND bench_foundation --benchmark_min_time=0.01 --benchmark_filter=ClassifyState)
  set_tests_properties(bench_foundation_smoke PROPERTIES LABELS smoke TIMEOUT 300)
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/hull_gain_benchmarks.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/planner_benchmarks.cmake OPTIONAL)
