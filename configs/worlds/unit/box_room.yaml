# A closed 10 m x 10 m room (inner faces at x, y = 0 and 10). Hand-checkable reachable area:
# the robot centre (radius 0.3 m, footprint cells within 0.3 m at 0.1 m) stays 0.3 m away from
# the walls, i.e. 94 x 94 cells of 0.1 m = 88.36 m^2.
name: box_room
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [11.0, 11.0, 3.0]}
start: {x: 5.0, y: 5.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [-0.1, -0.1], to: [10.1, -0.1], thickness: 0.2, height: 2.5}
  - {from: [10.1, -0.1], to: [10.1, 10.1], thickness: 0.2, height: 2.5}
  - {from: [10.1, 10.1], to: [-0.1, 10.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 10.1], to: [-0.1, -0.1], thickness: 0.2, height: 2.5}
