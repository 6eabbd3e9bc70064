# Railing alcove: the railing room of Fig. 2 of the Graph Gain paper, plus an alcove behind the
# railing that no pose in front of the railing can see.
#
# In railing_room.yaml the LiDAR sees most of the back part through the railing, so a robot
# that never goes around the railing still observes nearly all of the map, and observed coverage
# alone cannot show the failure of Fig. 2. This world adds a closet in the back part's north-west
# corner whose 2.5 m walls hide it from the whole front part: only a robot that drives around
# the railing's end completes the map.
#
# A closed 20 m x 20 m room (wall inner faces at x, y = 0 and 20; the wall centre lines are
# 0.1 m outside). As in railing_room.yaml, a railing with rails at 0.35 m and 1.0 m runs along
# y = 12 from the west wall to x = 18.4 and cuts the room into a front part (y < 12, where the
# robot starts) and a back part (y > 12). The robot's body (0.2 m to 0.6 m above the ground)
# cannot pass the lower rail, so the back part is reachable only around the railing's east end,
# through the 1.56 m gap between the end post (edge at x = 18.44) and the east wall (x = 20).
#
# The alcove is closed by two walls, 0.2 m thick and 2.5 m high: its south wall along y = 15
# (faces at y = 14.9 and 15.1) from the west wall to x = 6, and its east wall along x = 6 (faces
# at x = 5.9 and 6.1) from y = 15 to y = 18 (its end reaches y = 18.1). The robot drives in
# through the 1.9 m wide entrance between that end and the north wall, at x = 6, y = 18.1 to 20.
# Inside, the floor spans x = 0 to 5.9 and y = 15.1 to 20 (28.9 m^2).
#
#        y=20 +----------------------------------------+
#             |  alcove  :                             |
#             |  (hidden)  <- entrance 1.9 m           |
#             |          |   back part: seen through   |
#             |          |   the railing, reachable    |
#        y=15 |----------+   only through the gap      |
#             |                  [step 0.4]   shrub    |
#        y=12 |================railing===========|     |  <- gap 1.56 m at the east end
#             |                cone                    |
#             |       shrub                [step 0.4]  |
#             |  S (start, facing north)               |
#         y=0 +----------------------------------------+
#            x=0       x=6                            x=20
#
# Why no front pose sees into the alcove's core (x < 5.9, y < 18.1): the sensor sits 0.75 m
# above the floor, below the 2.5 m walls, so a ray that passes over a wall is rising and stays
# above 2.5 m behind it. The floor and the sensor-height slab behind a wall can therefore only
# be reached by rays that meet the wall below its top, and those end on it. In plan view, a line
# from a front pose (y < 12) to a point of the core rises in y all the way, so it cannot come in
# from the north through the entrance: it crosses the south wall (from x < 6) or the east wall
# (from x > 6, below the wall's end at y = 18.1). The VLP-16's +15 degree beam clears a 2.5 m
# wall only from 6.5 m away or more, and it keeps rising behind the wall, far above the 0.55 m to
# 0.95 m slab that the planner needs to see.
#
# Only the strip north of y = 18.1, next to the entrance, is partly visible from the front
# part, along lines through the entrance. tests/world/test_railing_alcove.cpp checks all of this
# by ray casting.
#
# Obstacles lower than the sensor but taller than the 0.2 m step limit: two shrubs and a cone
# (the LiDAR sees over them, the robot must drive around them) and two 0.4 m platforms that the
# robot cannot climb (their tops are not reachable floor).
name: railing_alcove
resolution: 0.1
bounds: {min: [-1.0, -1.0, -0.5], max: [21.0, 21.0, 3.0]}
# Start in the front part, 6 m south of the railing and 4 m from the west wall, facing the
# railing (yaw = pi/2), as in railing_room.yaml.
start: {x: 4.0, y: 6.0, yaw: 1.5707963}
floor: {height: 0.0, thickness: 0.2}
walls:
  # Outer walls, 0.2 m thick, 2.5 m high: centre lines 0.1 m outside the inner faces; each wall
  # extends thickness/2 past its ends, so the corners are closed.
  - {from: [-0.1, -0.1], to: [20.1, -0.1], thickness: 0.2, height: 2.5}
  - {from: [20.1, -0.1], to: [20.1, 20.1], thickness: 0.2, height: 2.5}
  - {from: [20.1, 20.1], to: [-0.1, 20.1], thickness: 0.2, height: 2.5}
  - {from: [-0.1, 20.1], to: [-0.1, -0.1], thickness: 0.2, height: 2.5}
  # The alcove's south wall: it starts on the west wall's centre line, so the corner is closed,
  # and its end cap reaches x = 6.1, flush with the east wall's outer face.
  - {from: [-0.1, 15.0], to: [6.0, 15.0], thickness: 0.2, height: 2.5}
  # The alcove's east wall: from the south wall's end to y = 18 (end cap at y = 18.1), leaving
  # the 1.9 m entrance to the north wall.
  - {from: [6.0, 15.0], to: [6.0, 18.0], thickness: 0.2, height: 2.5}
railings:
  # The railing of railing_room.yaml: starts at the west wall's inner face (its first post
  # touches the wall, so there is no gap there) and ends at x = 18.4 (end post and rails reach
  # x = 18.44). Posts every <= 1.0 m (19 gaps of 0.968 m), 1.1 m high, 0.08 m square; rails
  # 0.06 m thick.
  - {from: [0.0, 12.0], to: [18.4, 12.0], post_spacing: 1.0, post_size: 0.08, height: 1.1,
     rails: [0.35, 1.0], rail_thickness: 0.06}
shrubs:
  # Front part: a shrub near the start and a traffic cone in the middle of the room.
  - {kind: shrub, center: [6.5, 7.0], radius: 0.6, height: 0.5}
  - {kind: cone, center: [11.0, 8.5], radius: 0.3, height: 0.6}
  # Back part: a low shrub, visible through the railing from the start.
  - {kind: shrub, center: [16.0, 15.5], radius: 0.5, height: 0.4}
steps:
  # Two 0.4 m platforms (twice the step limit): one in the front part, and one in the back part
  # with 1.4 m of floor between it and the railing and 4 m to the north wall, so the way from
  # the gap to the alcove stays wide.
  - {min: [14.0, 2.5], max: [17.0, 5.5], height: 0.4}
  - {min: [10.0, 13.5], max: [13.0, 16.0], height: 0.4}
