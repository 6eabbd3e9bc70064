# Two 6 m x 5 m rooms joined by a 1.2 m door, on a floor at an odd height (z = 1.37 m): the
# exploration tests' small world. The start room's scans see little of the other room through
# the door, so a run completes only when the robot drives through it.
name: explore_two_rooms
resolution: 0.1
bounds: {min: [-1.0, -1.0, 0.87], max: [13.0, 6.0, 4.0]}
start: {x: 2.5, y: 2.5, yaw: 0.0}
floor: {height: 1.37, thickness: 0.2}
walls:
  - {from: [-0.1, -0.1], to: [12.1, -0.1]}
  - {from: [12.1, -0.1], to: [12.1, 5.1]}
  - {from: [12.1, 5.1], to: [-0.1, 5.1]}
  - {from: [-0.1, 5.1], to: [-0.1, -0.1]}
  # The partition at x = 6 with its door near the south wall.
  - {from: [6.0, -0.1], to: [6.0, 5.1], doors: [{at: 1.2, width: 1.2}]}
