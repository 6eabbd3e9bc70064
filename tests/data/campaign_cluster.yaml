# The campaign of the cluster tests (tests/scripts/test_slurm.sh, test_parallel_shards.sh): the
# two-room world, both gains, two seeds = 4 short runs (a few CPU seconds in all), so that each
# of 2 shards holds 2 runs (shard i/2: both methods of seed 2 + i).
name: cluster
worlds: [explore_two_rooms_run.yaml]
methods: [graph, unknown]
seeds: [3, 4]
timeout_s: 300.0
progress_period_s: 2.0
