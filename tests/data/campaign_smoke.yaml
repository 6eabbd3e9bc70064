# The smoke campaign of tests/scripts/test_bench_cli.sh: the two-room world, both gains, one seed.
name: smoke
worlds: [explore_two_rooms_run.yaml]
methods: [graph, unknown]
seeds: [3]
timeout_s: 300.0
progress_period_s: 2.0
