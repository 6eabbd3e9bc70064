# Exploration of the Freiburg building 079 scan (../shared/data/geb079.bt, see
# configs/real_maps/geb079.yaml) as ground truth: the robot starts in the corridor. The scan's
# never-observed cells are unobserved (no LiDAR return, neither obstacle nor ground), as the
# real-map config recommends. Needs the ../shared/data folder beside the project.
world: ../real_maps/geb079.yaml
seed: 1
gain:
  method: graph     # graph | unknown
loop:
  max_sim_time_s: 3600.0
