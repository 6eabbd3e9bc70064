# The planner benchmark of tests/scripts/test_bench_planner_cli.sh: problems saved from the
# two-room world, every planner configuration, two runs each.
name: planner_smoke
explore_configs: [explore_two_rooms_run.yaml]
planners: [graph_gain, unknown_gain, rrt, rrt_connect, prm]
runs: 2
time_limit_s: 1.0
progress_period_s: 0.01
