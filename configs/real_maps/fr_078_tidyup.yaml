# Freiburg building 078, the cluttered tidy-up room (../shared/data/fr_078_tidyup.bt, 0.05 m).
# A real scan: never-observed cells are `unobserved` (configs/worlds/README.md). Its scanned floor
# is a band of returns up to 0.25 m thick, at -0.25 m near the start and -0.45 m across the
# room, with wide stretches no ray came back from. The scan floor model reads it with 0.2 m of
# height noise and holes up to 3 m wide (docs/decisions/0014-scan-floor-model.md): the reachable
# floor grows from 3.60 m^2 (the scan as it is) to 20.95 m^2; 47.10 m^2 is where a robot with a
# 0.4 m step limit, any slope and no floor rule fits (docs/results/2026-12-24-scanned-floors.md).
name: fr_078_tidyup
start: {x: -6.0, y: -4.0, yaw: 0.0}
source:
  file: ../../../shared/data/fr_078_tidyup.bt
  unknown: unobserved
  floor: {model: scan, noise_m: 0.2, max_hole_m: 3.0}
