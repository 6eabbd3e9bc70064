# Railing hall: the Graph Gain paper's failure case (f, i) of Unknown Gain, in a world nobody tuned
# to either gain.
#
# A long hall, 60 m x 14 m (wall inner faces at x = 0 and 60, y = 0 and 14). A railing with
# rails at 0.35 m and 1.0 m runs along y = 7 from the west wall to x = 58.4, so it cuts the hall
# into a south aisle (y < 7, where the robot starts) and a north aisle (y > 7). The LiDAR at
# 0.75 m sees the north aisle through the railing while the robot drives along the south one;
# the robot's body cannot pass the lower rail, so the north aisle is reachable only around the
# railing's east end, through the 1.56 m gap between the end post (edge at x = 58.44) and the
# east wall. While the robot is in the west half, that gap lies outside the 30 m sliding window.
#
# Nothing in the north aisle hides floor from the south aisle: a robot that never goes around
# the railing observes the whole hall (observed coverage reaches 100 %) but its graph never
# expands into the north aisle, which graph reach (docs/exploration.md) shows.
#
#        y=14 +------------------------------------------------------------+
#             |                                                            |
#             |  north aisle: seen through the railing, reachable only     |
#             |  through the gap at the east end                           |
#         y=7 |=======================railing========================|     |  <- gap 1.56 m
#             |  S  south aisle                                            |
#         y=0 +------------------------------------------------------------+
#            x=0                                                         x=60
#
# What Unknown Gain does here (the paper's Fig. 7 (f), (i)): the north aisle's cells are known
# once seen through the railing, so they give it no gain, and it has no reason to go there.
# Graph Gain counts the north aisle's cells outside its hull once its graph reaches through the
# gap, whatever the map knows.
name: railing_hall
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [61.0, 15.0, 3.0]}
# Start in the south aisle near the west wall, facing east along the hall.
start: {x: 3.0, y: 3.5, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  # Outer walls, 0.2 m thick, 2.5 m high: centre lines 0.1 m outside the inner faces; each wall
  # extends thickness/2 past its ends, so the corners are closed.
  - {from: [-0.1, -0.1], to: [60.1, -0.1], thickness: 0.2, height: 2.5}
  - {from: [60.1, -0.1], to: [60.1, 14.1], thickness: 0.2, height: 2.5}
  - {from: [60.1, 14.1], to: [-0.1, 14.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 14.1], to: [-0.1, -0.1], thickness: 0.2, height: 2.5}
railings:
  # From the west wall's inner face (no gap there) to x = 58.4 (end post and rails reach
  # x = 58.44): posts every <= 1.0 m, 1.1 m high, 0.08 m square; rails 0.06 m thick.
  - {from: [0.0, 7.0], to: [58.4, 7.0], post_spacing: 1.0, post_size: 0.08, height: 1.1,
     rails: [0.35, 1.0], rail_thickness: 0.06}
shrubs:
  # A few low obstacles the LiDAR sees over and the robot drives around.
  - {kind: shrub, center: [20.0, 3.0], radius: 0.6, height: 0.5}
  - {kind: cone, center: [40.0, 4.5], radius: 0.3, height: 0.6}
  - {kind: shrub, center: [30.0, 11.5], radius: 0.5, height: 0.4}
