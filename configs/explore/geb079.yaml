# Exploration of the Freiburg building 079 scan (../shared/data/geb079.bt) as ground truth: the
# robot starts in the corridor. The scan's never-observed cells are free air here
# (configs/real_maps/geb079_free.yaml says why `unobserved` cannot be explored). Needs the
# ../shared/data folder beside the project.
world: ../real_maps/geb079_free.yaml
seed: 1
gain:
  method: graph     # graph | unknown
loop:
  max_sim_time_s: 3600.0
