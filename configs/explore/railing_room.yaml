# Exploration of the railing room (configs/worlds/railing_room.yaml) with DSVP's indoor
# settings on graphgain's defaults. Every section is optional and the keys are checked strictly.
# The values written here are the defaults of the keys most often changed, not every key:
# `graphgain explore --config <file> --print-config` prints the effective config with every key,
# and docs/configuration.md lists every key with its default and unit.
world: ../worlds/railing_room.yaml
seed: 1
shadow_gain: false
robot:              # CMU's ground vehicle body as a cylinder, DSVP's 0.75 m sensor height
  shape: cylinder
  radius: 0.3
  body_height: 0.4
  ground_clearance: 0.2
  sensor_height: 0.75
  max_step: 0.2
  max_slope_deg: 30.0
  unobserved_floor: assume_level
sensor:             # Velodyne VLP-16 at the CMU simulator's 5 Hz, DSVP's 15 m map range
  num_beams: 16
  vertical_min_deg: -15.0
  vertical_max_deg: 15.0
  horizontal_samples: 360
  max_range: 15.0
  rate_hz: 5.0
map:                # DSVP's indoor OctoMap
  resolution: 0.3
  occupancy_threshold: 0.7
  max_range: 15.0
  # Keep occupied voxels: docs/decisions/0002-keep-occupied.md
  keep_occupied: true
  # Terrain evidence: docs/decisions/0008-terrain-evidence-in-built-in-worlds.md
  terrain_resolution: 0.1
  # Exact footprint: docs/decisions/0011-exact-footprint.md
  exact_footprint: true
  drop_clearance: 0.3
planner:            # ExplorationRRG (declareParam names); the window follows gain
  min_extension: 0.8
  max_extension: 1.0
  connection_radius: 3.0
  min_vertex_spacing: 0.8
  max_new_nodes: 200
  min_new_nodes_with_gain: 120
gain:
  method: graph     # graph | unknown
  ranking:          # DSVP's exploration gain (DualStateGraph::getGain)
    min_gain_range_m: 3.0
    direction_coeff: 0.2
    degressive_coeff: 0.3
    surround_range_m: 4.0
    dtw_log_floor: 1.0
    # Density term off: docs/decisions/0001-density-term-off.md
    density_coeff: 0.0
  range_m: 5.0
  min_effective_gain: 10.0
  window_half_extent_m: [15.0, 15.0, 5.0]
hull:
  downsample_cell: 0.5
  max_edge_length: 1.2
  narrow_gap_length: 1.2
loop:
  max_speed_mps: 2.0
  max_yaw_rate_dps: 90.0
  control_dt_s: 0.05
  turn_in_place_deg: 0.0
  waypoint_tolerance_m: 0.1
  lookahead_m: 2.0
  planning_margin_m: 0.0
  backoff_m: 0.6
  replan_period_s: 2.0
  no_gain_windows: 2
  clean_radius_m: 3.0
  link_radius_m: 2.0
  max_iterations: 3000
  max_sim_time_s: 3600.0
  stall_time_s: 300.0
  progress_timeout_s: 30.0
  # The end without frontiers: docs/decisions/0005-end-without-frontiers.md
  end_without_frontiers: true
