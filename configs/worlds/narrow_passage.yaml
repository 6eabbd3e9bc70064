# Two open halls of 30 m x 30 m joined by a 1.1 m wide passage 10 m long, for issue #22
# section 4: the robot must pass the passage, which its 0.6 m body clears by 0.25 m on each side,
# and explore the far hall. The west hall (x 0.1 to 29.9) holds the start at (5, 15), facing
# east; the passage runs from x 30 to 40 (y 14.5 to 15.6); the east hall spans x 40.1 to 69.9.
# Pillars, crates and a shrub stand in both halls. Every face lies on the 0.1 m grid.
name: narrow_passage
resolution: 0.1
bounds: {min: [-1.0, -1.0, -1.0], max: [71.0, 31.0, 3.0]}
start: {x: 5.0, y: 15.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  # West hall.
  - {from: [0.0, 0.0], to: [30.0, 0.0]}
  - {from: [0.0, 30.0], to: [30.0, 30.0]}
  - {from: [0.0, 0.0], to: [0.0, 30.0]}
  - {from: [30.0, 0.0], to: [30.0, 30.0], doors: [{at: 15.05, width: 1.1, height: 2.5}]}
  # The passage.
  - {from: [30.0, 14.4], to: [40.0, 14.4]}
  - {from: [30.0, 15.7], to: [40.0, 15.7]}
  # East hall.
  - {from: [40.0, 0.0], to: [70.0, 0.0]}
  - {from: [40.0, 30.0], to: [70.0, 30.0]}
  - {from: [70.0, 0.0], to: [70.0, 30.0]}
  - {from: [40.0, 0.0], to: [40.0, 30.0], doors: [{at: 15.05, width: 1.1, height: 2.5}]}
cylinders:
  - {center: [10.0, 8.0], radius: 0.3}
  - {center: [20.0, 22.0], radius: 0.3}
  - {center: [22.0, 9.0], radius: 0.4}
  - {center: [50.0, 10.0], radius: 0.3}
  - {center: [60.0, 21.0], radius: 0.3}
  - {center: [55.0, 25.0], radius: 0.4}
boxes:
  - {min: [8.0, 20.0, 0.0], max: [9.2, 21.6, 1.2]}
  - {min: [24.0, 3.0, 0.0], max: [26.0, 4.0, 1.0]}
  - {min: [48.0, 18.0, 0.0], max: [49.2, 19.6, 1.2]}
  - {min: [63.0, 5.0, 0.0], max: [65.0, 6.0, 1.0]}
shrubs:
  - {center: [14.0, 25.0], radius: 0.5, height: 0.5}
  - {kind: cone, center: [58.0, 14.0], radius: 0.3, height: 0.6}
