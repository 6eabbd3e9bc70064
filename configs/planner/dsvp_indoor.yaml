# One local planning iteration as DSVP's indoor configuration, with Graph Gain (DSVP's Unknown
# Gain: `graphgain plan --gain unknown`, or `method: unknown` below).
# planner: ExplorationRRG's parameters (the declareParam names; 0 = auto, see docs/planner.md).
planner:
  window_half_x: 15.0
  window_half_y: 15.0
  min_extension: 0.8
  max_extension: 1.0
  connection_radius: 3.0
  min_vertex_spacing: 0.8
  max_new_nodes: 200
  min_new_nodes_with_gain: 120
  goal_bias: 0.05
  sample_radius: 0.0
# gain: the volumetric gain and DSVP's exploration gain.
gain:
  method: graph              # graph | unknown
  range_m: 5.0
  slab_below_m: 0.4
  slab_above_m: 0.4
  cell_size_m: 0.0           # 0: the map resolution
  crossing_rule: nearest     # nearest | first_in_order | any
  edge_passability: both     # both | at_least_one
  min_effective_gain: 10.0
  vertical_fov_deg: 30.0
  reproduce_dsvp_fov_bug: false
  clip_to_window: true
  window_half_extent_m: [15.0, 15.0, 5.0]  # x, y: the planner's window_half_x/y (one window)
  ranking:
    min_gain_range_m: 3.0
    direction_coeff: 0.2
    degressive_coeff: 0.3
    surround_range_m: 4.0
    density_coeff: 0.1
    dtw_log_floor: 1.0
# hull: the concave hull P_ch (2 x robot diameter = 1.2 m).
hull:
  downsample_cell: 0.5
  max_edge_length: 1.2
  narrow_gap_length: 1.2
  narrow_gap_measure: opening # opening | chain
  label_precedence: [occupied, beyond_window, unknown, successful]
