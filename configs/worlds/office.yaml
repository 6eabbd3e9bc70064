# A single-storey office of 48 m x 30 m with standard 0.9 m (36 in) doors, for issue #22: the
# doors that a 0.3 m voxel map closes to a 0.6 m robot (see docs/decisions/0011-exact-footprint.md).
#
# Layout: an east-west corridor (y 13.8 to 16.2, 2.4 m wide) crosses a north-south corridor
# (x 23.1 to 25.3, 2.2 m wide, running the full depth). Each of the four blocks has a row of four
# offices on the corridor (about 5.5 m x 5.8 m), each with one 0.9 m door to the corridor, and
# behind them two back rooms (about 11.3 m x 7.5 m) whose only door is a 0.9 m door from one of
# the offices: 24 rooms. Doors are placed off the 0.3 m voxel grid at different offsets; several
# sit in a room's corner, flush with the partition wall (one of them is the only door into a back
# room). Cabinets, a meeting table and a pillar stand in some rooms. The robot starts in an
# office (x 5.9 to 11.4, y 7.8 to 13.6), facing east. Every wall is 0.2 m thick and 2.5 m high,
# its centre line on a 0.1 m multiple, so every face and door edge is on the 0.1 m grid.
name: office
resolution: 0.1
bounds: {min: [-1.0, -1.0, -1.0], max: [49.0, 31.0, 3.0]}
start: {x: 8.6, y: 10.7, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [0.0, 0.0], to: [48.0, 0.0]}
  - {from: [0.0, 30.0], to: [48.0, 30.0]}
  - {from: [0.0, 0.0], to: [0.0, 30.0]}
  - {from: [48.0, 0.0], to: [48.0, 30.0]}
  - {from: [23.0, 0.0], to: [23.0, 13.7]}
  - {from: [23.0, 16.3], to: [23.0, 30.0]}
  - {from: [25.4, 0.0], to: [25.4, 13.7]}
  - {from: [25.4, 16.3], to: [25.4, 30.0]}
  - {from: [0.0, 13.7], to: [23.0, 13.7], doors: [{at: 1.45, width: 0.9}, {at: 8.75, width: 0.9}, {at: 16.65, width: 0.9}, {at: 21.35, width: 0.9}]}
  - {from: [5.8, 13.7], to: [5.8, 7.7]}
  - {from: [11.5, 13.7], to: [11.5, 7.7]}
  - {from: [17.2, 13.7], to: [17.2, 7.7]}
  - {from: [0.0, 7.7], to: [23.0, 7.7], doors: [{at: 2.15, width: 0.9}, {at: 13.35, width: 0.9}]}
  - {from: [11.5, 7.7], to: [11.5, 0.0]}
  - {from: [25.4, 13.7], to: [48.0, 13.7], doors: [{at: 1.05, width: 0.9}, {at: 8.95, width: 0.9}, {at: 13.55, width: 0.9}, {at: 22.05, width: 0.9}]}
  - {from: [31.0, 13.7], to: [31.0, 7.7]}
  - {from: [36.7, 13.7], to: [36.7, 7.7]}
  - {from: [42.4, 13.7], to: [42.4, 7.7]}
  - {from: [25.4, 7.7], to: [48.0, 7.7], doors: [{at: 3.45, width: 0.9}, {at: 13.15, width: 0.9}]}
  - {from: [36.7, 7.7], to: [36.7, 0.0]}
  - {from: [0.0, 16.3], to: [23.0, 16.3], doors: [{at: 2.55, width: 0.9}, {at: 10.95, width: 0.9}, {at: 13.15, width: 0.9}, {at: 20.95, width: 0.9}]}
  - {from: [5.8, 16.3], to: [5.8, 22.3]}
  - {from: [11.5, 16.3], to: [11.5, 22.3]}
  - {from: [17.2, 16.3], to: [17.2, 22.3]}
  - {from: [0.0, 22.3], to: [23.0, 22.3], doors: [{at: 2.15, width: 0.9}, {at: 16.65, width: 0.9}]}
  - {from: [11.5, 22.3], to: [11.5, 30.0]}
  - {from: [25.4, 16.3], to: [48.0, 16.3], doors: [{at: 4.35, width: 0.9}, {at: 6.85, width: 0.9}, {at: 16.45, width: 0.9}, {at: 19.85, width: 0.9}]}
  - {from: [31.0, 16.3], to: [31.0, 22.3]}
  - {from: [36.7, 16.3], to: [36.7, 22.3]}
  - {from: [42.4, 16.3], to: [42.4, 22.3]}
  - {from: [25.4, 22.3], to: [48.0, 22.3], doors: [{at: 3.45, width: 0.9}, {at: 16.45, width: 0.9}]}
  - {from: [36.7, 22.3], to: [36.7, 30.0]}
boxes:
  # Cabinets against the back walls of four offices (0.6 m deep, 1.9 m high).
  - {min: [3.8, 7.8, 0.0], max: [5.0, 8.4, 1.9]}
  - {min: [32.0, 7.8, 0.0], max: [33.2, 8.4, 1.9]}
  - {min: [18.5, 21.6, 0.0], max: [19.7, 22.2, 1.9]}
  - {min: [44.0, 21.6, 0.0], max: [45.2, 22.2, 1.9]}
  # A meeting table in a back room, as high as the sensor.
  - {min: [29.0, 2.5, 0.0], max: [33.0, 4.0, 0.75]}
cylinders:
  - {center: [5.8, 3.8], radius: 0.3, height: 2.5}
  - {center: [17.3, 26.2], radius: 0.3, height: 2.5}
