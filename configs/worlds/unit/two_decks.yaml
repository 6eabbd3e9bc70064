# Two storeys for the storey tests (issue #23): a floor at an odd height, 0.17 m, and a deck
# 2.1 m above it (top at 2.27 m, 0.3 m thick) over the whole 24 m x 10 m room, joined by a ramp of
# 8 degrees (2.1 m over 14.9 m, a sloped slab 0.3 m thick) that rises eastwards along the north
# wall through a well in the deck. A railing on the deck runs along the well's south and west
# edges. A car on the deck, a crate on the floor below. The robot starts on the lower floor.
name: two_decks
resolution: 0.1
bounds: {min: [-0.5, -0.5, -0.5], max: [24.5, 10.5, 4.5]}
start: {x: 1.5, y: 2.0, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [0.0, 0.0], to: [24.0, 0.0], height: 3.5}
  - {from: [0.0, 10.0], to: [24.0, 10.0], height: 3.5}
  - {from: [0.0, 0.0], to: [0.0, 10.0], height: 3.5}
  - {from: [24.0, 0.0], to: [24.0, 10.0], height: 3.5}
slabs:
  - {min: [0.0, 0.0], max: [24.0, 10.0], z: 2.27, thickness: 0.3,
     openings: [{min: [3.0, 7.2], max: [19.0, 10.0]}]}
ramps:
  - {from: [4.1, 8.65], to: [19.0, 8.65], width: 2.5, rise: 2.1, thickness: 0.3}
railings:
  - {from: [3.0, 7.2], to: [19.0, 7.2], base: 2.27, rails: [0.35, 1.0]}
  - {from: [3.0, 7.2], to: [3.0, 9.9], base: 2.27, rails: [0.35, 1.0]}
boxes:
  - {min: [8.0, 2.0, 2.27], max: [12.5, 3.8, 3.77]}
  - {min: [14.0, 3.0, 0.17], max: [16.0, 5.0, 1.17]}
