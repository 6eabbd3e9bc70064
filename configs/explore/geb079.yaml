# Exploration of the Freiburg building 079 scan (../shared/data/geb079.bt) as ground truth: the
# robot starts in the corridor. The scan's never-observed cells are free air here
# (configs/real_maps/geb079_free.yaml says why `unobserved` cannot be explored). Needs the
# ../shared/data folder beside the project.
world: ../real_maps/geb079_free.yaml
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
map:
  # 0.15 m voxels, not DSVP's 0.3 m: the corridor's doorway near x = 11 m leaves 0.6 m between
  # the occupied 0.3 m voxels, the robot's diameter, so the planner could not pass it and both
  # gains ended with no candidate at 69.7 % observed; at 0.15 m both reach 100 % (seed 1).
  resolution: 0.15
  keep_occupied: true
  # No terrain evidence: the scan's floor has holes (cells the Freiburg scan never saw, free in
  # this ground truth), and the simulated rays pass through them and on under the floor, which
  # the evidence reads as drops all round the start (36.97 % observed, the robot never left its
  # start; the ground truth ignores such holes). The evidence assumes a watertight floor.
  terrain_resolution: 0.0
loop:
  max_sim_time_s: 3600.0
