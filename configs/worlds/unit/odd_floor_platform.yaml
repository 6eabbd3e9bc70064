# A 12 m x 6 m hall whose floor lies at an odd height (0.17 m) with a 0.4 m platform across it
# from x = 5.0 to 7.0 (twice the step limit), for the terrain evidence tests: in 0.3 m voxels the
# floor's surface lies in [0, 0.3) and the platform's in [0.3, 0.6), so the voxels show a 0.3 m
# step, within the classifier's step limit plus its half-voxel tolerance.
name: odd_floor_platform
resolution: 0.1
bounds: {min: [-1.0, -3.5, -1.5], max: [13.0, 3.5, 3.0]}
start: {x: 1.0, y: 0.0, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [-0.1, -3.1], to: [12.1, -3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, -3.1], to: [-0.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [12.1, -3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
steps:
  - {min: [5.0, -3.0], max: [7.0, 3.0], height: 0.4}
