# Exploration of the Freiburg building 079 scan (../shared/data/geb079.bt) as ground truth: the
# robot starts in the corridor. The scan's never-observed cells are free air here
# (configs/real_maps/geb079_free.yaml says why `unobserved` cannot be explored). Needs the
# ../shared/data folder beside the project.
world: ../real_maps/geb079_free.yaml
seed: 1
gain:
  method: graph     # graph | unknown
  ranking:
    # Density term off: docs/decisions/0001-density-term-off.md
    density_coeff: 0.0
map:
  # 0.15 m voxels, not DSVP's 0.3 m: the corridor's doorway near x = 11 m leaves 0.6 m between
  # the occupied 0.3 m voxels, the robot's diameter, so the planner could not pass it and both
  # gains ended with no candidate at 69.7 % observed; at 0.15 m both reach 100 % (seed 1).
  resolution: 0.15
  keep_occupied: true
  # The terrain evidence is on (the exploration default), on the scan floor model's floor
  # (docs/decisions/0014-scan-floor-model.md); before that model it was off here.
  # The exact footprint is off: with 0.15 m voxels its core's sensor slab reaches voxels beside
  # the robot that the LiDAR's lowest beam never sees, so the first motion out of the start is
  # "unobserved" (decision 0014); the voxels check the whole footprint.
  exact_footprint: false
loop:
  max_sim_time_s: 3600.0
