# Exploration of the default world (configs/worlds/indoor_corridors.yaml, 130 m x 100 m,
# 7426 m^2 of reachable floor) with graphgain's defaults (DSVP indoor; see railing_room.yaml for
# the full list). A complete exploration takes tens of minutes of simulated time.
world: ../worlds/indoor_corridors.yaml
seed: 1
gain:
  method: graph     # graph | unknown
  ranking:
    # DSVP's node-density bonus exp(density_coeff * N) is off in every exploration config: the
    # RRG keeps 300-400 nodes in the window (DSVP caps its graph near 120), so in a room already
    # explored N reaches ~80 and e^8 outweighs any volumetric gain, and the robot lingered there
    # (default world, seed 2: 3.9 % observed after 400 s with it, 33.3 % without). The official
    # Graph Gain code comments the term out as well. The library default stays DSVP's 0.1.
    density_coeff: 0.0
loop:
  max_sim_time_s: 7200.0
