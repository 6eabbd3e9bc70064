# Freiburg building 079 (../shared/data/geb079.bt) with never-observed cells taken as free air,
# for exploration runs. With `unobserved` (geb079.yaml) the simulated LiDAR gets no return from
# the scan's never-observed cells and cannot see past them, so the corridor's unobserved pockets
# at sensor height stay unknown to the robot for good, and its planner (which needs an observed
# slab around the sensor) never passes them: an exploration ends at 25 % observed coverage in the
# corridor's west end. Taken as free, rays pass those pockets; floor holes become drops (the
# reachable floor shrinks from 59.60 to 57.92 m^2).
name: geb079
start: {x: -2.0, y: 0.0, yaw: 0.0}
source: {file: ../../../shared/data/geb079.bt, unknown: free}
