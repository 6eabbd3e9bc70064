# The exploration issue's acceptance campaign: the default indoor world and both railing worlds,
# both gains, seeds 1-5, each run capped at 3600 s of simulated time (the default world's 7426 m^2
# of floor take Graph Gain 2100-2400 s to reach 99 % on its quicker seeds), with the other gain
# timed on the same trees.
# Run: graphgain bench explore --campaign configs/campaigns/acceptance.yaml --out out/acceptance
#        --jobs 2 && scripts/report out/acceptance
name: acceptance
worlds:
  - ../explore/indoor_corridors.yaml
  - ../explore/railing_room.yaml
  - ../explore/railing_alcove.yaml
methods: [graph, unknown]
seeds: [1, 2, 3, 4, 5]
max_sim_time_s: 3600.0
timeout_s: 5400.0
shadow_gain: true
progress_period_s: 10.0
