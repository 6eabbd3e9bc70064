# A 30 m x 6 m lane with one of each obstacle kind across it, for classification tests.
# x = 5: railing (rails at 0.35 and 1.0 m: the sensor at 0.75 m sees through); x = 10: shrubs;
# x = 15: a 1 m deep ditch; x = 20: a 0.4 m step up; x = 25: a wall with a 1 m door.
name: obstacle_lane
resolution: 0.1
bounds: {min: [-1.0, -3.5, -1.5], max: [31.0, 3.5, 3.0]}
start: {x: 1.0, y: 0.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  - {from: [-0.1, -3.1], to: [30.1, -3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 3.1], to: [30.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [25.0, -3.0], to: [25.0, 3.0], thickness: 0.2, height: 2.5, doors: [{at: 3.0, width: 1.0, height: 2.1}]}
railings:
  - {from: [5.0, -3.0], to: [5.0, 3.0], post_spacing: 1.0, post_size: 0.08, height: 1.1, rails: [0.35, 1.0], rail_thickness: 0.06}
shrubs:
  - {center: [10.0, -2.25], radius: 0.8, height: 0.5}
  - {center: [10.0, -0.75], radius: 0.8, height: 0.5}
  - {center: [10.0, 0.75], radius: 0.8, height: 0.5, kind: cone}
  - {center: [10.0, 2.25], radius: 0.8, height: 0.5}
ditches:
  - {min: [14.5, -3.0], max: [15.5, 3.0], depth: 1.0}
steps:
  - {min: [20.0, -3.0], max: [22.0, 3.0], height: 0.4}
