# A start room (x 0.1 to 5.9, y 0.1 to 4.9) whose only exit is a standard 0.9 m door in its
# north-east corner (x 5.0 to 5.9, flush with the east wall), for issue #22: a corridor north of
# it leads through 0.9 m doors to a second room east of the start room and to a room in the north.
# The doors' edges lie off the map's 0.3 m voxel grid. At 0.3 m voxels without the exact
# footprint (docs/decisions/0011-exact-footprint.md) the robot never leaves the start room.
name: corner_door
resolution: 0.1
bounds: {min: [-1.0, -1.0, -1.0], max: [13.0, 13.0, 3.0]}
start: {x: 2.0, y: 2.5, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [0.0, 0.0], to: [12.0, 0.0], thickness: 0.2, height: 2.5}
  - {from: [0.0, 0.0], to: [0.0, 12.0], thickness: 0.2, height: 2.5}
  - {from: [12.0, 0.0], to: [12.0, 12.0], thickness: 0.2, height: 2.5}
  - {from: [0.0, 12.0], to: [12.0, 12.0], thickness: 0.2, height: 2.5}
  - {from: [6.0, 0.0], to: [6.0, 5.0], thickness: 0.2, height: 2.5}
  - {from: [0.0, 5.0], to: [12.0, 5.0], thickness: 0.2, height: 2.5, doors: [{at: 5.45, width: 0.9}, {at: 8.65, width: 0.9}]}
  - {from: [0.0, 7.5], to: [12.0, 7.5], thickness: 0.2, height: 2.5, doors: [{at: 2.45, width: 0.9}]}
