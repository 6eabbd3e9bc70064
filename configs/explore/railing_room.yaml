# Exploration of the railing room (configs/worlds/railing_room.yaml) with DSVP's indoor
# settings on graphgain's defaults. Every section is optional; the values written here are the
# defaults, so that this file documents them (the keys are checked strictly), except where a
# comment says why an exploration config departs from the library default.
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
  # Misses never clear an occupied voxel (the library default is OctoMap's rule, false): the
  # rays between a railing's rails would clear the voxel the rails occupy a fifth of.
  keep_occupied: true
  # Terrain evidence from the exact rays at 0.1 m cells (0: none, the library default): a ray
  # that passed below the floor within drop_clearance of the footprint makes the state a drop
  # (a pit's rim inside a 0.3 m voxel), and the exact heights under a footprint the voxels show
  # uneven must keep within the step limit (a 0.4 m platform on a floor at 0.17 m).
  terrain_resolution: 0.1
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
    # DSVP's node-density bonus exp(density_coeff * N) is off in every exploration config: the
    # RRG keeps 300-400 nodes in the window (DSVP caps its graph near 120), so in a room already
    # explored N reaches ~80 and e^8 outweighs any volumetric gain, and the robot lingered there
    # (default world, seed 2: 3.9 % observed after 400 s with it, 33.3 % without). The official
    # Graph Gain code comments the term out as well. The library default stays DSVP's 0.1.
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
  end_without_frontiers: true   # no frontier left, no gain for progress_timeout_s: the end
