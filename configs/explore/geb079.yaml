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
  # No terrain evidence: docs/decisions/0003-no-terrain-evidence-on-geb079.md
  terrain_resolution: 0.0
  # so the voxels check the whole footprint (docs/decisions/0011-exact-footprint.md)
  exact_footprint: false
loop:
  max_sim_time_s: 3600.0
