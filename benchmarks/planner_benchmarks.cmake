# ExplorationRRG versus OMPL's RRT with the same checker, and the cost split of one attempt.
gg_add_benchmark(bench_planner SOURCES bench_planner.cpp DEPS gg_bench_scenarios gg::planners
                 SMOKE_FILTER Split)
