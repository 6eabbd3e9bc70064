# ExplorationRRG versus OMPL's RRT with the same checker, and the cost split of one attempt.
gg_add_benchmark(bench_planner SOURCES bench_planner.cpp DEPS gg_bench_scenarios gg::planners
                 SMOKE_FILTER Split)
# One exploration iteration end to end (the demo's first and the map snapshot's), per
# saturation_attempts; target_compile_definitions gives it the built-in worlds.
gg_add_benchmark(bench_planner_iteration SOURCES bench_planner_iteration.cpp
                 DEPS gg_bench_scenarios gg::planners_gain gg::config SMOKE_FILTER "Demo.*/500")
target_compile_definitions(bench_planner_iteration PRIVATE
                           GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
