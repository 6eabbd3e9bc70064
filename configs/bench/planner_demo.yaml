# Planner run-time benchmark of the demo
# (graphgain bench planner --config configs/bench/planner_demo.yaml --problems out/demo/runs):
# the problems are local iterations saved by `graphgain explore --save-snapshots`; each runs
# through ompl::tools::Benchmark with ExplorationRRG deciding by Graph Gain and by Unknown Gain,
# and with OMPL's RRT, RRTConnect and PRM reaching the viewpoint the exploration chose.
name: planner_demo
# The settings of the problems: each problem uses the config it was saved with (file hash).
explore_configs:
  - ../explore/indoor_corridors.yaml
  - ../explore/railing_room.yaml
  - ../explore/railing_alcove.yaml
planners: [graph_gain, unknown_gain, rrt, rrt_connect, prm]
runs: 3
time_limit_s: 1.0
goal_tolerance_m: 0.5
seed: 1
