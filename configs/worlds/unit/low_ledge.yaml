# The hall of odd_floor_platform.yaml (floor at an odd height, 0.17 m) with a 0.28 m ledge from
# x = 5 to 7 instead of its 0.4 m platform, for the terrain evidence tests: more than the robot
# steps (0.2 m, and the ground truth's 0.25 m) and less than one 0.3 m map voxel. The cells of
# the ledge's face hold a run of returns from the floor up to the ledge's top, which a ray
# grazing the edge passes just above: their ground is the top, as a ramp's side is where its
# treads rise by 0.1 m within a cell.
name: low_ledge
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
  - {min: [5.0, -3.0], max: [7.0, 3.0], height: 0.28}
