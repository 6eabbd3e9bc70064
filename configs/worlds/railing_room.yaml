# Railing room: the situation of Fig. 2 of the Graph Gain paper.
#
# A closed 20 m x 20 m room (wall inner faces at x, y = 0 and 20; the wall centre lines are
# 0.1 m outside). A railing runs west to east along y = 12 from the west wall to x = 18.4, so it
# cuts the room into a front part (y < 12, where the robot starts) and a back part (y > 12).
# The railing has rails at 0.35 m and 1.0 m: the LiDAR at 0.75 m looks between the rails and
# sees most of the back part from the start (within the LiDAR's 15 m range), but the robot's
# body (0.2 m to 0.6 m above the ground) cannot pass the lower rail. The back part is reachable
# only around the railing's east end, through the 1.56 m gap between the end post (edge at
# x = 18.44) and the east wall (x = 20). A planner that takes "seen free space behind the
# railing" for reachable tries to drive through the railing; one that plans on reachable space
# drives around its end.
#
#        y=20 +----------------------------------------+
#             |  back part: seen through the railing,  |
#             |  reachable only through the gap        |
#             |  [step 0.4]                 shrub      |
#        y=12 |================railing===========|     |  <- gap 1.56 m at the east end
#             |                cone                    |
#             |       shrub                [step 0.4]  |
#             |  S (start, facing north)               |
#         y=0 +----------------------------------------+
#            x=0                                      x=20
#
# Obstacles lower than the sensor but taller than the 0.2 m step limit: two shrubs and a cone
# (the LiDAR sees over them, the robot must drive around them) and two 0.4 m platforms that the
# robot cannot climb (their tops are not reachable floor).
name: railing_room
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [21.0, 21.0, 3.0]}
# Start in the front part, 6 m south of the railing and 4 m from the west wall, facing the
# railing (yaw = pi/2): the back wall is 14 m away, within the LiDAR range.
start: {x: 4.0, y: 6.0, yaw: 1.5707963}
floor: {height: 0.0, thickness: 0.2}
walls:
  # Outer walls, 0.2 m thick, 2.5 m high: centre lines 0.1 m outside the inner faces; each wall
  # extends thickness/2 past its ends, so the corners are closed.
  - {from: [-0.1, -0.1], to: [20.1, -0.1], thickness: 0.2, height: 2.5}
  - {from: [20.1, -0.1], to: [20.1, 20.1], thickness: 0.2, height: 2.5}
  - {from: [20.1, 20.1], to: [-0.1, 20.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 20.1], to: [-0.1, -0.1], thickness: 0.2, height: 2.5}
railings:
  # The railing: starts at the west wall's inner face (its first post touches the wall, so there
  # is no gap there) and ends at x = 18.4 (end post and rails reach x = 18.44). Posts every
  # <= 1.0 m (19 gaps of 0.968 m), 1.1 m high, 0.08 m square; rails 0.06 m thick.
  - {from: [0.0, 12.0], to: [18.4, 12.0], post_spacing: 1.0, post_size: 0.08, height: 1.1,
     rails: [0.35, 1.0], rail_thickness: 0.06}
shrubs:
  # Front part: a shrub near the start and a traffic cone in the middle of the room.
  - {kind: shrub, center: [6.5, 7.0], radius: 0.6, height: 0.5}
  - {kind: cone, center: [11.0, 8.5], radius: 0.3, height: 0.6}
  # Back part: a low shrub, visible through the railing from the start.
  - {kind: shrub, center: [14.0, 16.0], radius: 0.5, height: 0.4}
steps:
  # Two 0.4 m platforms (twice the step limit): one in the front part, one in the back part.
  - {min: [14.0, 2.5], max: [17.0, 5.5], height: 0.4}
  - {min: [2.0, 15.0], max: [5.0, 18.0], height: 0.4}
