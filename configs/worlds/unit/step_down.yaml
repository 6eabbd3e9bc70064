# A 12 m x 6 m hall whose floor lies at an odd height (0.17 m) and steps down 0.1 m at x = 5.0,
# for the terrain evidence tests: seen from the upper side, the step's edge hides the lower floor
# just beyond it (the rays that graze the edge land farther on), so those cells hold passes below
# the upper floor and no return of their own, as the foot of every tread of a ramp in a 0.1 m
# world does seen from up the ramp. The robot may step down 0.1 m.
name: step_down
resolution: 0.1
bounds: {min: [-1.0, -3.5, -1.5], max: [13.0, 3.5, 3.0]}
start: {x: 1.0, y: 0.0, yaw: 0.0}
floor: {height: 0.17, thickness: 0.2}
walls:
  - {from: [-0.1, -3.1], to: [12.1, -3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, -3.1], to: [-0.1, 3.1], thickness: 0.2, height: 2.5}
  - {from: [12.1, -3.1], to: [12.1, 3.1], thickness: 0.2, height: 2.5}
ditches:
  - {min: [5.0, -3.0], max: [12.0, 3.0], depth: 0.1}
