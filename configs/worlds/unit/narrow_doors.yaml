# A 10 m x 8 m hall whose floor lies at an odd height (0.17 m), divided at x = 5 by a wall with
# three openings, for the exact footprint (docs/decisions/0011-exact-footprint.md): a standard
# 0.9 m door (y -2.2 to -1.3) whose jambs lie a third and two thirds into the map's 0.3 m voxels,
# a 0.9 m door flush in the north corner (y 3.1 to 4.0, against the north wall's face, off the
# voxel grid too), and a
# 0.5 m gap (y 0.6 to 1.1) that the 0.6 m robot cannot pass.
name: narrow_doors
resolution: 0.1
bounds: {min: [-1.0, -5.0, -1.5], max: [11.0, 5.0, 3.0]}
start: {x: 2.0, y: 0.0, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [0.0, -4.0], to: [10.0, -4.0], thickness: 0.2, height: 2.5}
  - {from: [0.0, 4.1], to: [10.0, 4.1], thickness: 0.2, height: 2.5}
  - {from: [0.0, -4.0], to: [0.0, 4.1], thickness: 0.2, height: 2.5}
  - {from: [10.0, -4.0], to: [10.0, 4.1], thickness: 0.2, height: 2.5}
  - {from: [5.0, -4.0], to: [5.0, 4.1], thickness: 0.2, height: 2.5,
     doors: [{at: 2.25, width: 0.9}, {at: 4.85, width: 0.5}, {at: 7.55, width: 0.9}]}
