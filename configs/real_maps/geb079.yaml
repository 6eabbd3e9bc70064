# Freiburg building 079 (../shared/data/geb079.bt, 0.08 m). The real scan leaves many cells
# unobserved even inside the corridor at body height, so unknown cells are treated as free here
# (rays pass through them); only observed occupied cells are solid.
name: geb079
start: {x: 0.0, y: 0.0, yaw: 0.0}
source: {file: ../../../shared/data/geb079.bt, unknown: free}
