# Exploration of the default world (configs/worlds/indoor_corridors.yaml, 130 m x 100 m,
# 7426 m^2 of reachable floor) with graphgain's defaults (DSVP indoor; every key and its default:
# docs/configuration.md). A complete exploration takes tens of minutes of simulated time.
world: ../worlds/indoor_corridors.yaml
seed: 1
gain:
  method: graph     # graph | unknown
  ranking:
    # Density term off: docs/decisions/0001-density-term-off.md
    density_coeff: 0.0
loop:
  max_sim_time_s: 7200.0
