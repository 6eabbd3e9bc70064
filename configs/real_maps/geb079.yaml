# Freiburg building 079 (../shared/data/geb079.bt, 0.08 m). A real scan: never-observed cells
# (floor holes, pockets at body height) are `unobserved` (configs/worlds/README.md): no LiDAR
# return, and only the map's own observed cells are obstacles or ground. The start stands on the
# lowest standable surface of its column (the corridor floor, at z = 0.0 after quantisation).
name: geb079
start: {x: -2.0, y: 0.0, yaw: 0.0}
source: {file: ../../../shared/data/geb079.bt, unknown: unobserved}
