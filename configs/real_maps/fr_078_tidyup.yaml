# Freiburg building 078, the cluttered tidy-up room (../shared/data/fr_078_tidyup.bt, 0.05 m).
# A real scan: never-observed cells are `unobserved` (configs/worlds/README.md). Its scanned floor
# is rough (up to 0.25 m under the footprint), so little of it passes the 0.2 m step rule.
name: fr_078_tidyup
start: {x: -6.0, y: -4.0, yaw: 0.0}
source: {file: ../../../shared/data/fr_078_tidyup.bt, unknown: unobserved}
