find_package(benchmark REQUIRED)

# gg_add_benchmark(<name> SOURCES ... DEPS ... SMOKE_FILTER <regex>): a Google Benchmark
# executable, plus (with tests) a ctest smoke run of the benchmarks matching SMOKE_FILTER that
# keeps it compiling and running; the smoke run measures nothing. tests/ is on the include path
# because some benchmarks share generators and oracles with the tests.
function(gg_add_benchmark name)
  cmake_parse_arguments(ARG "" "SMOKE_FILTER" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  gg_set_target_properties(${name})
  if(GG_BUILD_TESTS)
    add_test(NAME ${name}_smoke
             COMMAND ${name} --benchmark_min_time=0.01 "--benchmark_filter=${ARG_SMOKE_FILTER}")
    # A filter that matches nothing exits 0; the message makes such a smoke run fail.
    set_tests_properties(${name}_smoke PROPERTIES LABELS smoke TIMEOUT 300
                         FAIL_REGULAR_EXPRESSION "Failed to match any benchmarks")
  endif()
endfunction()

# The shared benchmark scenario: the default world and a LiDAR-made map snapshot.
add_library(gg_bench_scenarios STATIC map_snapshot.cpp)
target_link_libraries(gg_bench_scenarios PUBLIC gg::config gg::sensor benchmark::benchmark)
target_include_directories(gg_bench_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gg_bench_scenarios PRIVATE
                           GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
gg_set_target_properties(gg_bench_scenarios)

gg_add_benchmark(bench_foundation SOURCES bench_foundation.cpp DEPS gg_bench_scenarios
                 SMOKE_FILTER ClassifyState)
target_compile_definitions(bench_foundation PRIVATE GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

include(${CMAKE_CURRENT_SOURCE_DIR}/hull_gain_benchmarks.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/planner_benchmarks.cmake)

# The exploration loop: sim speed and per-phase medians over the first simulated minute (the
# garage: 200 s).
gg_add_benchmark(bench_explore SOURCES bench_explore.cpp DEPS gg::explore gg::config
                 SMOKE_FILTER "BM_Explore/0/0")
target_compile_definitions(bench_explore PRIVATE GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
