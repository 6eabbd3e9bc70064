# Exploration of the default world (configs/worlds/indoor_corridors.yaml, 130 m x 100 m,
# 7426 m^2 of reachable floor) with graphgain's defaults (DSVP indoor; see railing_room.yaml for
# the full list). A complete exploration takes tens of minutes of simulated time.
world: ../worlds/indoor_corridors.yaml
seed: 1
gain:
  method: graph     # graph | unknown
loop:
  max_sim_time_s: 7200.0
