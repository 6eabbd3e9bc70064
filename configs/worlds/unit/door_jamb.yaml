# A 8 m x 6 m hall whose floor lies at an odd height (0.17 m), divided at x = 4 by a wall with a
# 1.2 m door (y from -0.5 to 0.7), for the terrain evidence's body check: the jambs cover a third
# and two thirds of the map's 0.3 m voxels they lie in ([-0.6, -0.3) and [0.6, 0.9)), and the
# rays through the door pass through the rest of those voxels.
name: door_jamb
resolution: 0.1
bounds: {min: [-1.0, -3.5, -1.5], max: [9.0, 3.5, 3.0]}
start: {x: 1.0, y: 0.15, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [-0.1, -3.1], to: [8.1, -3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 3.1], to: [8.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, -3.1], to: [-0.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [8.1, -3.1], to: [8.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [4.0, -3.0], to: [4.0, 3.0], thickness: 0.2, height: 2.5, doors: [{at: 3.1, width: 1.2}]}
