# A 12 m x 6 m hall whose floor lies at an odd height (0.17 m) with a 1 m deep pit across it
# from x = 5.0 to 7.0, for the terrain evidence tests: the pit's rim at x = 5.0 lies inside the
# map's 0.3 m voxel [4.8, 5.1), which holds the rim's returns and so shows floor 0.2 m beyond it.
name: odd_floor_pit
resolution: 0.1
bounds: {min: [-1.0, -3.5, -1.5], max: [13.0, 3.5, 3.0]}
start: {x: 1.0, y: 0.0, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [-0.1, -3.1], to: [12.1, -3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, -3.1], to: [-0.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [12.1, -3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
ditches:
  - {min: [5.0, -3.0], max: [7.0, 3.0], depth: 1.0}
