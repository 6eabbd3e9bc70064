# The demo campaign (scripts/demo): the default indoor world and both railing worlds, both gains,
# seeds 1-3, every run capped at 300 s of simulated time (the railing worlds are explored within
# it, the default world in part) so that the campaign ends well within 15 minutes on two cores.
# Run: graphgain bench explore --campaign configs/campaigns/demo.yaml --out out/demo --jobs 2
name: demo
worlds:
  - ../explore/indoor_corridors.yaml
  - ../explore/railing_room.yaml
  - ../explore/railing_alcove.yaml
methods: [graph, unknown]
seeds: [1, 2, 3]
max_sim_time_s: 300.0
timeout_s: 1200.0
shadow_gain: true
progress_period_s: 5.0
# Every run saves the planning problems of iterations 0, 40, 80, ... for the planner run-time
# benchmark that scripts/demo runs next (configs/bench/planner_demo.yaml).
save_snapshots: every:40
