# An open outdoor area for issue #22 section 4: a fenced 80 m x 80 m field (fence 1.5 m high,
# x and y from -40 to 40) on ground that rises 2 cm per metre eastwards and 1 cm northwards (1.3
# degrees; 2.4 m from corner to corner) with +-5 cm of noise on a 1 m lattice. Three sheds, a
# parked car, rocks, trees and bushes stand scattered on it; the start is at the centre, with
# 4 m of clear ground round it. Obstacle positions: a fixed pseudo-random layout (seed 5, at
# least 2 m of free ground between any two), written out here.
name: outdoor
resolution: 0.1
bounds: {min: [-41.0, -41.0, -0.5], max: [41.0, 41.0, 7.5]}
start: {x: 0.0, y: 0.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2, slope: [0.02, 0.01], noise: {amplitude: 0.05, spacing: 1.0, seed: 3}}
walls:
  # The fence.
  - {from: [-40.0, -40.0], to: [40.0, -40.0], height: 1.5}
  - {from: [40.0, -40.0], to: [40.0, 40.0], height: 1.5}
  - {from: [40.0, 40.0], to: [-40.0, 40.0], height: 1.5}
  - {from: [-40.0, 40.0], to: [-40.0, -40.0], height: 1.5}
boxes:
  - {min: [6.3, 16.4, 0.0], max: [12.3, 20.4, 2.8]}  # shed
  - {min: [19.4, 31.6, 0.0], max: [25.4, 35.6, 2.8]}  # shed
  - {min: [30.7, 9.3, 0.0], max: [36.7, 13.3, 2.8]}  # shed
  - {min: [28.3, -30.3, 0.0], max: [32.7, -28.5, 1.5]}  # car
  - {min: [-3.10, -20.10, 0.0], max: [-1.70, -18.50, 0.9]}  # rock
  - {min: [2.80, 5.05, 0.0], max: [3.80, 6.15, 0.5]}  # rock
  - {min: [-37.45, -21.95, 0.0], max: [-36.55, -21.05, 0.6]}  # rock
  - {min: [-17.45, 31.20, 0.0], max: [-16.15, 32.00, 0.8]}  # rock
  - {min: [19.65, -26.40, 0.0], max: [20.75, -25.40, 0.9]}  # rock
  - {min: [8.30, -28.95, 0.0], max: [9.50, -27.85, 0.7]}  # rock
  - {min: [-22.80, -22.00, 0.0], max: [-21.40, -21.20, 1.0]}  # rock
  - {min: [36.30, 27.60, 0.0], max: [37.10, 29.00, 0.9]}  # rock
  - {min: [2.60, 12.80, 0.0], max: [3.40, 14.20, 0.6]}  # rock
  - {min: [-23.05, 33.10, 0.0], max: [-21.75, 33.90, 0.4]}  # rock
cylinders:
  - {center: [-23.1, 19.4], radius: 0.22, height: 5.0}  # tree
  - {center: [32.7, 33.6], radius: 0.32, height: 5.0}  # tree
  - {center: [-11.8, -11.0], radius: 0.32, height: 5.0}  # tree
  - {center: [1.9, 20.9], radius: 0.29, height: 5.0}  # tree
  - {center: [-29.8, 18.9], radius: 0.35, height: 5.0}  # tree
  - {center: [22.6, 27.3], radius: 0.34, height: 5.0}  # tree
  - {center: [-35.2, 33.9], radius: 0.25, height: 5.0}  # tree
  - {center: [-31.1, -12.1], radius: 0.26, height: 5.0}  # tree
  - {center: [8.4, 31.8], radius: 0.18, height: 5.0}  # tree
  - {center: [-12.2, 32.2], radius: 0.32, height: 5.0}  # tree
  - {center: [3.4, -14.3], radius: 0.34, height: 5.0}  # tree
  - {center: [-13.9, -24.5], radius: 0.25, height: 5.0}  # tree
  - {center: [-32.1, -26.7], radius: 0.29, height: 5.0}  # tree
  - {center: [-25.7, -34.3], radius: 0.29, height: 5.0}  # tree
  - {center: [37.0, 2.5], radius: 0.3, height: 5.0}  # tree
  - {center: [-7.2, -20.0], radius: 0.18, height: 5.0}  # tree
  - {center: [7.1, 24.8], radius: 0.31, height: 5.0}  # tree
  - {center: [-3.4, -5.9], radius: 0.27, height: 5.0}  # tree
  - {center: [-35.5, -0.5], radius: 0.28, height: 5.0}  # tree
  - {center: [25.7, -28.1], radius: 0.23, height: 5.0}  # tree
  - {center: [-29.9, -5.0], radius: 0.27, height: 5.0}  # tree
  - {center: [-26.7, 26.2], radius: 0.3, height: 5.0}  # tree
  - {center: [-15.6, -3.6], radius: 0.28, height: 5.0}  # tree
  - {center: [36.2, -3.5], radius: 0.29, height: 5.0}  # tree
  - {center: [-0.9, 17.4], radius: 0.16, height: 5.0}  # tree
  - {center: [-1.6, -15.9], radius: 0.18, height: 5.0}  # tree
  - {center: [-7.3, -26.9], radius: 0.24, height: 5.0}  # tree
  - {center: [-9.3, 37.1], radius: 0.28, height: 5.0}  # tree
  - {center: [-0.1, -12.3], radius: 0.19, height: 5.0}  # tree
  - {center: [-31.2, -17.3], radius: 0.29, height: 5.0}  # tree
  - {center: [-10.5, 21.7], radius: 0.28, height: 5.0}  # tree
  - {center: [20.9, 14.8], radius: 0.16, height: 5.0}  # tree
  - {center: [-10.4, 15.5], radius: 0.24, height: 5.0}  # tree
  - {center: [-16.7, -1.1], radius: 0.2, height: 5.0}  # tree
  - {center: [11.4, 6.1], radius: 0.16, height: 5.0}  # tree
  - {center: [-37.1, 3.6], radius: 0.18, height: 5.0}  # tree
  - {center: [-18.9, 13.0], radius: 0.21, height: 5.0}  # tree
  - {center: [-2.8, 24.1], radius: 0.19, height: 5.0}  # tree
  - {center: [-11.6, 10.9], radius: 0.19, height: 5.0}  # tree
  - {center: [18.1, 24.9], radius: 0.16, height: 5.0}  # tree
shrubs:
  - {center: [-16.8, -6.8], radius: 0.5, height: 0.7}  # bush
  - {center: [-9.6, -35.3], radius: 0.7, height: 1.0}  # bush
  - {center: [6.1, 34.8], radius: 0.9, height: 0.8}  # bush
  - {center: [24.2, -6.1], radius: 0.5, height: 1.0}  # bush
  - {center: [23.8, 10.8], radius: 0.7, height: 0.8}  # bush
  - {center: [7.3, 4.9], radius: 0.9, height: 0.9}  # bush
  - {center: [8.3, -11.3], radius: 0.7, height: 1.0}  # bush
  - {center: [-29.8, 5.0], radius: 0.7, height: 0.7}  # bush
  - {center: [-9.4, -5.2], radius: 0.9, height: 0.6}  # bush
  - {center: [-20.8, -15.8], radius: 0.6, height: 1.0}  # bush
  - {center: [35.9, -9.1], radius: 0.5, height: 1.0}  # bush
  - {center: [7.3, -18.3], radius: 0.8, height: 0.8}  # bush
  - {center: [-6.4, -13.7], radius: 0.6, height: 1.0}  # bush
  - {center: [-28.7, 9.2], radius: 1.0, height: 0.6}  # bush
  - {center: [21.4, -19.3], radius: 0.7, height: 0.8}  # bush
  - {center: [-17.7, -26.2], radius: 0.7, height: 0.7}  # bush
  - {center: [8.2, -1.9], radius: 0.6, height: 0.9}  # bush
  - {center: [19.8, -15.1], radius: 0.9, height: 0.5}  # bush
  - {center: [-15.4, 2.3], radius: 0.6, height: 1.0}  # bush
  - {center: [18.6, 6.9], radius: 0.9, height: 0.9}  # bush
