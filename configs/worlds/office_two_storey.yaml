# A two-storey office for issue #23: 40 m x 20 m, the ground floor at 0.0 m and the upper floor
# at 3.0 m (0.3 m slabs, 2.7 m of headroom), under a roof at 6.3 m. Both floors have a 2.4 m
# east-west corridor (y 8.8 to 11.2) with four offices south of it behind standard 0.9 m doors
# (one flush in a room's corner); north of the corridor the ground floor is a lobby and the upper
# floor an open-plan office with desks.
#
# The floors are joined by a ramp of 8 degrees (3.0 m over 21.35 m, solid) that rises eastwards
# along the north wall (y 17.5 to 19.9, x 6.0 to 27.35) through a well in the upper floor, and by
# a stair (18 steps of 0.167 m x 0.28 m, x 33.0 to 38.04, y 12.0 to 13.2) through a second well:
# this robot cannot climb stairs (a 0.6 m footprint spans two or three treads, 0.33-0.5 m of
# height, beyond the 0.2 m step limit), so the ground truth must read them as impassable and the
# ramp as the only way up. Railings on the upper floor guard both wells. The robot starts in the
# lobby, facing east.
name: office_two_storey
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [41.0, 21.0, 7.0]}
start: {x: 3.0, y: 14.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [0.0, 0.0], to: [40.0, 0.0], height: 6.3}
  - {from: [0.0, 20.0], to: [40.0, 20.0], height: 6.3}
  - {from: [0.0, 0.0], to: [0.0, 20.0], height: 6.3}
  - {from: [40.0, 0.0], to: [40.0, 20.0], height: 6.3}
  # The ground floor: the corridor's south wall and the offices.
  - {from: [0.0, 8.8], to: [40.0, 8.8], height: 2.7, base: 0.0, doors: [{at: 1.45, width: 0.9}, {at: 14.35, width: 0.9}, {at: 25.15, width: 0.9}, {at: 36.05, width: 0.9}]}
  - {from: [10.0, 0.0], to: [10.0, 8.8], height: 2.7, base: 0.0}
  - {from: [20.0, 0.0], to: [20.0, 8.8], height: 2.7, base: 0.0}
  - {from: [30.0, 0.0], to: [30.0, 8.8], height: 2.7, base: 0.0}
  - {from: [0.0, 11.2], to: [40.0, 11.2], height: 2.7, base: 0.0, doors: [{at: 5.0, width: 2.0}, {at: 20.0, width: 3.0}, {at: 30.0, width: 2.0}]}
  # The upper floor: the corridor's south wall and the offices.
  - {from: [0.0, 8.8], to: [40.0, 8.8], height: 2.7, base: 3.0, doors: [{at: 8.65, width: 0.9}, {at: 10.55, width: 0.9}, {at: 27.95, width: 0.9}, {at: 39.45, width: 0.9}]}
  - {from: [10.0, 0.0], to: [10.0, 8.8], height: 2.7, base: 3.0}
  - {from: [20.0, 0.0], to: [20.0, 8.8], height: 2.7, base: 3.0}
  - {from: [30.0, 0.0], to: [30.0, 8.8], height: 2.7, base: 3.0}
  - {from: [0.0, 11.2], to: [40.0, 11.2], height: 2.7, base: 3.0, doors: [{at: 5.0, width: 2.0}, {at: 20.0, width: 3.0}, {at: 30.0, width: 2.0}]}
slabs:
  - {min: [0.0, 0.0], max: [40.0, 20.0], z: 3.0, thickness: 0.3,
     openings: [{min: [5.5, 17.3], max: [27.35, 20.0]}, {min: [32.5, 11.9], max: [38.6, 13.4]}]}
  - {min: [0.0, 0.0], max: [40.0, 20.0], z: 6.3, thickness: 0.3}
ramps:
  - {from: [6.0, 18.7], to: [27.35, 18.7], width: 2.4, rise: 3.0}
steps:
  # The stair: step k is solid from the floor to its tread, over the rest of the flight.
  - {min: [33.00, 12.0], max: [38.04, 13.2], height: 0.167}
  - {min: [33.28, 12.0], max: [38.04, 13.2], height: 0.333}
  - {min: [33.56, 12.0], max: [38.04, 13.2], height: 0.500}
  - {min: [33.84, 12.0], max: [38.04, 13.2], height: 0.667}
  - {min: [34.12, 12.0], max: [38.04, 13.2], height: 0.833}
  - {min: [34.40, 12.0], max: [38.04, 13.2], height: 1.000}
  - {min: [34.68, 12.0], max: [38.04, 13.2], height: 1.167}
  - {min: [34.96, 12.0], max: [38.04, 13.2], height: 1.333}
  - {min: [35.24, 12.0], max: [38.04, 13.2], height: 1.500}
  - {min: [35.52, 12.0], max: [38.04, 13.2], height: 1.667}
  - {min: [35.80, 12.0], max: [38.04, 13.2], height: 1.833}
  - {min: [36.08, 12.0], max: [38.04, 13.2], height: 2.000}
  - {min: [36.36, 12.0], max: [38.04, 13.2], height: 2.167}
  - {min: [36.64, 12.0], max: [38.04, 13.2], height: 2.333}
  - {min: [36.92, 12.0], max: [38.04, 13.2], height: 2.500}
  - {min: [37.20, 12.0], max: [38.04, 13.2], height: 2.667}
  - {min: [37.48, 12.0], max: [38.04, 13.2], height: 2.833}
  - {min: [37.76, 12.0], max: [38.04, 13.2], height: 3.000}
railings:
  - {from: [5.5, 17.2], to: [27.35, 17.2], base: 3.0, rails: [0.35, 1.0]}
  - {from: [5.4, 17.2], to: [5.4, 19.9], base: 3.0, rails: [0.35, 1.0]}
  - {from: [32.4, 11.8], to: [38.7, 11.8], base: 3.0, rails: [0.35, 1.0]}
  - {from: [32.4, 13.5], to: [38.7, 13.5], base: 3.0, rails: [0.35, 1.0]}
  - {from: [32.4, 11.8], to: [32.4, 13.5], base: 3.0, rails: [0.35, 1.0]}
boxes:
  # Lobby: a reception desk and benches.
  - {min: [12.0, 13.0, 0.0], max: [15.0, 14.0, 1.1]}
  - {min: [20.0, 15.5, 0.0], max: [23.0, 16.1, 0.45]}
  # Upper open plan: desks.
  - {min: [4.0, 13.0, 3.0], max: [7.2, 14.6, 3.75]}
  - {min: [10.0, 13.0, 3.0], max: [13.2, 14.6, 3.75]}
  - {min: [16.0, 13.0, 3.0], max: [19.2, 14.6, 3.75]}
  - {min: [22.0, 13.0, 3.0], max: [25.2, 14.6, 3.75]}
  # Offices: a cabinet per office on each floor.
  - {min: [2.0, 0.3, 0.0], max: [4.0, 0.9, 1.8]}
  - {min: [12.0, 0.3, 0.0], max: [14.0, 0.9, 1.8]}
  - {min: [22.0, 0.3, 0.0], max: [24.0, 0.9, 1.8]}
  - {min: [32.0, 0.3, 0.0], max: [34.0, 0.9, 1.8]}
  - {min: [2.0, 0.3, 3.0], max: [4.0, 0.9, 4.8]}
  - {min: [12.0, 0.3, 3.0], max: [14.0, 0.9, 4.8]}
  - {min: [22.0, 0.3, 3.0], max: [24.0, 0.9, 4.8]}
  - {min: [32.0, 0.3, 3.0], max: [34.0, 0.9, 4.8]}
