# A three-deck parking garage for issue #23 (multi-storey buildings), after the CMU exploration
# benchmark's garage that the Graph Gain paper's and DSVP's experiments use, at a smaller scale:
# 40 m x 30 m, decks at 0.0 m (the ground floor), 2.8 m and 5.6 m (0.3 m slabs, 2.5 m of headroom),
# the top deck open to the sky behind a 1.1 m parapet.
#
# Ramps, 7.5 degrees (2.8 m over 21.3 m), solid from the deck they start on: the ground floor's
# ramp rises eastwards along the south wall (y 0.1 to 3.1, x 8.0 to 29.3) through a well in the
# middle deck; the middle deck's ramp rises westwards along the north wall (y 26.8 to 29.9, x 32.0
# to 10.7) through a well in the top deck. (A 0.3 m sloped slab with space below, `thickness`,
# leaves a sliver of free space under its foot that rays from the side clear, so the robot's map
# lost the foot's surface voxels: a garage ramp rests on the deck.) Railings on the upper deck
# guard each well. The top deck has an 8 m x 6 m atrium (x 16 to 24, y 12 to 18) behind railings,
# open to the middle deck below. Pillars (0.3 m radius) stand on an 8 m grid on the two covered
# decks, parked cars (1.8 m x 4.5 m x 1.5 m boxes) in rows along the south and north of each deck.
# The robot starts on the ground floor at the west end, facing east.
name: garage
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [41.0, 31.0, 8.0]}
start: {x: 3.0, y: 15.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [0.0, 0.0], to: [40.0, 0.0], height: 6.7}
  - {from: [0.0, 30.0], to: [40.0, 30.0], height: 6.7}
  - {from: [0.0, 0.0], to: [0.0, 30.0], height: 6.7}
  - {from: [40.0, 0.0], to: [40.0, 30.0], height: 6.7}
slabs:
  - {min: [0.0, 0.0], max: [40.0, 30.0], z: 2.8, thickness: 0.3,
     openings: [{min: [6.0, 0.0], max: [29.3, 3.3]}]}
  - {min: [0.0, 0.0], max: [40.0, 30.0], z: 5.6, thickness: 0.3,
     openings: [{min: [10.7, 26.6], max: [34.0, 30.0]}, {min: [16.0, 12.0], max: [24.0, 18.0]}]}
ramps:
  - {from: [8.0, 1.6], to: [29.3, 1.6], width: 3.0, rise: 2.8}
  - {from: [32.0, 28.35], to: [10.7, 28.35], width: 3.1, rise: 2.8, base: 2.8}
railings:
  # The ground floor's ramp well, on the middle deck.
  - {from: [6.0, 3.4], to: [29.3, 3.4], base: 2.8, rails: [0.35, 1.0]}
  - {from: [5.9, 0.1], to: [5.9, 3.4], base: 2.8, rails: [0.35, 1.0]}
  # The middle deck's ramp well, on the top deck.
  - {from: [10.7, 26.5], to: [34.1, 26.5], base: 5.6, rails: [0.35, 1.0]}
  - {from: [34.1, 26.5], to: [34.1, 29.9], base: 5.6, rails: [0.35, 1.0]}
  # The atrium, on the top deck.
  - {from: [15.9, 11.9], to: [24.1, 11.9], base: 5.6, rails: [0.35, 1.0]}
  - {from: [15.9, 18.1], to: [24.1, 18.1], base: 5.6, rails: [0.35, 1.0]}
  - {from: [15.9, 11.9], to: [15.9, 18.1], base: 5.6, rails: [0.35, 1.0]}
  - {from: [24.1, 11.9], to: [24.1, 18.1], base: 5.6, rails: [0.35, 1.0]}
cylinders:
  - {center: [8.0, 10.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [8.0, 20.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [16.0, 10.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [16.0, 20.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [24.0, 10.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [24.0, 20.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [32.0, 10.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [32.0, 20.0], radius: 0.3, height: 2.5, base: 0.0}
  - {center: [8.0, 10.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [8.0, 20.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [16.0, 10.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [16.0, 20.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [24.0, 10.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [24.0, 20.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [32.0, 10.0], radius: 0.3, height: 2.5, base: 2.8}
  - {center: [32.0, 20.0], radius: 0.3, height: 2.5, base: 2.8}
boxes:
  # Cars on the deck at 0.0 m.
  - {min: [10.0, 5.0, 0.0], max: [11.8, 9.5, 1.5]}
  - {min: [13.0, 5.0, 0.0], max: [14.8, 9.5, 1.5]}
  - {min: [19.0, 5.0, 0.0], max: [20.8, 9.5, 1.5]}
  - {min: [27.0, 5.0, 0.0], max: [28.8, 9.5, 1.5]}
  - {min: [34.0, 5.0, 0.0], max: [35.8, 9.5, 1.5]}
  - {min: [6.0, 20.5, 0.0], max: [7.8, 25.0, 1.5]}
  - {min: [12.0, 20.5, 0.0], max: [13.8, 25.0, 1.5]}
  - {min: [21.0, 20.5, 0.0], max: [22.8, 25.0, 1.5]}
  - {min: [30.0, 20.5, 0.0], max: [31.8, 25.0, 1.5]}
  # Cars on the deck at 2.8 m.
  - {min: [11.0, 5.0, 2.8], max: [12.8, 9.5, 4.3]}
  - {min: [17.0, 5.0, 2.8], max: [18.8, 9.5, 4.3]}
  - {min: [25.0, 5.0, 2.8], max: [26.8, 9.5, 4.3]}
  - {min: [33.0, 5.0, 2.8], max: [34.8, 9.5, 4.3]}
  - {min: [8.0, 20.5, 2.8], max: [9.8, 25.0, 4.3]}
  - {min: [15.0, 20.5, 2.8], max: [16.8, 25.0, 4.3]}
  - {min: [27.0, 20.5, 2.8], max: [28.8, 25.0, 4.3]}
  # Cars on the deck at 5.6 m.
  - {min: [12.0, 5.0, 5.6], max: [13.8, 9.5, 7.1]}
  - {min: [28.0, 5.0, 5.6], max: [29.8, 9.5, 7.1]}
  - {min: [20.0, 20.5, 5.6], max: [21.8, 25.0, 7.1]}
  - {min: [36.0, 20.5, 5.6], max: [37.8, 25.0, 7.1]}
