# Indoor corridors: the default world, modelled on the CMU "indoor corridors" exploration
# benchmark (130 m x 100 m of long, narrow corridors forming loops, rooms off the corridors).
# This is a re-creation with the primitives of configs/worlds/README.md, not a copy of the CMU
# mesh.
#
# Conventions of this file: every wall is 0.2 m thick and 2.5 m high (the defaults, so they are
# not repeated) and all coordinates below are wall CENTRE lines (a wall covers 0.1 m either side
# of its line and 0.1 m past both ends, so walls that meet on their lines close their corners).
# Doors are 1.2 m wide (one 1.5 m) and 2.1 m high (the default); a door's `at` is the distance of
# its centre from the wall's `from` point, and the comment after each wall gives the door
# centres in world coordinates. Clear widths below are between wall faces.
#
# Layout (x east, y north; not to scale; the building's inner faces are x 0.1..129.9,
# y 0.1..99.9). d = door, "=" between two rooms = a door connecting them, S = start,
# (core) = closed core, [stage], [dock] = 0.4 m platforms, (pit) = ditch:
#
#   y=100 +-----------------------------------------------------------------+
#         |  N1    |  N2    |  N3     |  N4    =  N5    |  N6      |  N7    |
#    y=88 +----d--------d--------d--------d---------d---------d---------d---+
#         |                   H3 corridor (2.8 m)                           |
#    y=85 |  +--------------+  +--d---------------+  +----d---------d----+  |
#         |  |    (core)    |  |B3a |   (core)    |  | C3a     | C3b     |  |
#         |  |--------------|  d    |             |  |---------+---------|  |
#         |  | A3a  |  A3b  |  |    |             |  |      (core)       |  |
#  y=63.2 |  +---d------d---+  +------------------+  +-------------------+  |
#         |                   H2 corridor (3.0 m)                           |
#    y=60 |  +------------d-+  +------------------+  +-------------------+  |
#         |  d A2b |core|A2c|  |back part [stage] |  |      (core)       |  |
#         |  |-----|    |   |  |=====railing====  |  |                   |  |
#         |  d A2a |    |   d  d front  :  part   d  |-------------------|  |
#         |  |     |    |   |  |        :         |  | C2a | C2b  | C2c  |  |
#    y=34 |  +--------------+  +---d--------d-----+  +--d-----d------d---+  |
#         |         S         H1 main corridor (3.8 m)                      |
#    y=30 |  +-d----d----d--+  +---d---------d----+  +-------------------+  |
#         |  |A1a |A1b |A1c |  | B1a (pit)= B1b   |  d C1b |  (core) |C1c|  |
#         |  |--------------|  |------------------|  |-----|         |   d  |
#         |  |    (core)    |  |      (core)      |  d C1a |         |   |  |
#         |  |              |  |------------------|  |     |         |   |  |
#         |  |              |  | B1s   [dock]     |  |     |         |   |  |
#   y=3.2 |  +--------------+  +--d------------d--+  +-----------------d-+  |
#         |                   south corridor (3.0 m)                        |
#     y=0 +-----------------------------------------------------------------+
#        x=0 3             40 43.6               84  86.8            126.8  130
#
# Corridors, between wall centre lines (clear width between the wall faces in brackets):
# north-south: west x 0..3 (2.8 m), V1 x 40..43.6 (3.4 m), V2 x 84..86.8 (2.6 m), east
# x 126.8..130 (3.0 m), each from the south wall to H3; east-west: south y 0..3.2 (3.0 m),
# H1 y 30..34 (3.8 m, the main corridor), H2 y 60..63.2 (3.0 m), H3 y 85..88 (2.8 m), each the
# full width. The 4 x 4 corridors form nine loops, one around each of the nine blocks.
#
# Blocks: each block (A1..C3) is closed by four walls; its rooms lie along one or two of its
# sides with doors onto the corridors, and the rest of the block is a closed core (no door: never
# seen, never reachable, like the service cores of a real building). 28 rooms in all.
#
# The railing hall (block B2, inner faces x 43.7..83.9, y 34.1..59.9) reproduces Fig. 2 of the
# Graph Gain paper at building scale: a railing along y = 50 (rails at 0.35 m and 1.0 m, so the
# LiDAR at 0.75 m sees through it and the robot body cannot pass) runs from the west wall to
# x = 82.4, leaving a 1.5 m gap at the east wall. The hall's doors are all in its south part, so
# the back part (y > 50) is reachable only around the railing's east end. A second railing in the
# back part, x = 72 from y = 50 to 56, makes the robot go around again to reach the back part's
# west side, where a 0.4 m stage stands; a short third railing divides the south part.
#
# Other terrain: a 1 m deep inspection pit (ditch) in workshop B1a, a 0.4 m loading dock (step)
# in store B1s, planters (shrubs) in the hall, traffic cones in the hall, the main corridor H1
# and V1.
#
# The robot starts in the main corridor H1 at (20, 32), facing east.
name: indoor_corridors
resolution: 0.1
bounds: {min: [-0.5, -0.5, -1.5], max: [130.5, 100.5, 3.0]}
start: {x: 20.0, y: 32.0, yaw: 0.0}
floor: {height: 0.0, thickness: 0.2}
walls:
  # ---- Outer boundary: centre lines on x = 0, 130 and y = 0, 100 (inner faces 0.1 m inside).
  - {from: [0.0, 0.0], to: [130.0, 0.0]}  # south
  - {from: [130.0, 0.0], to: [130.0, 100.0]}  # east
  - {from: [130.0, 100.0], to: [0.0, 100.0]}  # north
  - {from: [0.0, 100.0], to: [0.0, 0.0]}  # west
  # ---- Block A1: x 3.0..40.0, y 3.2..30.0: three offices on the main corridor H1; closed core to the south
  - {from: [3.0, 3.2], to: [40.0, 3.2]}  # south side
  - {from: [3.0, 30.0], to: [40.0, 30.0], doors: [{at: 6.0, width: 1.2}, {at: 19.0, width: 1.2}, {at: 31.0, width: 1.2}]}  # north side (doors at x = 9.0, 22.0, 34.0)
  - {from: [3.0, 3.2], to: [3.0, 30.0]}  # west side
  - {from: [40.0, 3.2], to: [40.0, 30.0]}  # east side
  - {from: [3.0, 21.0], to: [40.0, 21.0]}  # back wall of the offices
  - {from: [15.5, 21.0], to: [15.5, 30.0]}  # office A1a | A1b
  - {from: [28.0, 21.0], to: [28.0, 30.0]}  # office A1b | A1c
  # ---- Block B1: x 43.6..84.0, y 3.2..30.0: a long store on the south corridor, two workshops on H1 (one with a pit)
  - {from: [43.6, 3.2], to: [84.0, 3.2], doors: [{at: 6.4, width: 1.2}, {at: 33.4, width: 1.2}]}  # south side (doors at x = 50.0, 77.0)
  - {from: [43.6, 30.0], to: [84.0, 30.0], doors: [{at: 9.4, width: 1.2}, {at: 30.4, width: 1.2}]}  # north side (doors at x = 53.0, 74.0)
  - {from: [43.6, 3.2], to: [43.6, 30.0]}  # west side
  - {from: [84.0, 3.2], to: [84.0, 30.0]}  # east side
  - {from: [43.6, 11.2], to: [84.0, 11.2]}  # back wall of the store B1s
  - {from: [43.6, 20.0], to: [84.0, 20.0]}  # back wall of the workshops
  - {from: [63.8, 20.0], to: [63.8, 30.0], doors: [{at: 5.0, width: 1.2}]}  # workshop B1a | B1b, with a connecting door (doors at y = 25.0)
  # ---- Block C1: x 86.8..126.8, y 3.2..30.0: two rooms on V2, a long lab on the east corridor (also opens south)
  - {from: [86.8, 3.2], to: [126.8, 3.2], doors: [{at: 35.0, width: 1.2}]}  # south side (doors at x = 121.8)
  - {from: [86.8, 30.0], to: [126.8, 30.0]}  # north side
  - {from: [86.8, 3.2], to: [86.8, 30.0], doors: [{at: 6.8, width: 1.2}, {at: 19.8, width: 1.2}]}  # west side (doors at y = 10.0, 23.0)
  - {from: [126.8, 3.2], to: [126.8, 30.0], doors: [{at: 13.4, width: 1.2}]}  # east side (doors at y = 16.6)
  - {from: [96.8, 3.2], to: [96.8, 30.0]}  # back wall of rooms C1a, C1b
  - {from: [86.8, 16.6], to: [96.8, 16.6]}  # room C1a | C1b
  - {from: [116.8, 3.2], to: [116.8, 30.0]}  # back wall of lab C1c
  # ---- Block A2: x 3.0..40.0, y 34.0..60.0: two rooms on the west corridor, one through-room on V1 and H2
  - {from: [3.0, 34.0], to: [40.0, 34.0]}  # south side
  - {from: [3.0, 60.0], to: [40.0, 60.0], doors: [{at: 32.0, width: 1.2}]}  # north side (doors at x = 35.0)
  - {from: [3.0, 34.0], to: [3.0, 60.0], doors: [{at: 6.5, width: 1.2}, {at: 19.5, width: 1.2}]}  # west side (doors at y = 40.5, 53.5)
  - {from: [40.0, 34.0], to: [40.0, 60.0], doors: [{at: 13.0, width: 1.2}]}  # east side (doors at y = 47.0)
  - {from: [13.0, 34.0], to: [13.0, 60.0]}  # back wall of rooms A2a, A2b
  - {from: [3.0, 47.0], to: [13.0, 47.0]}  # room A2a | A2b
  - {from: [30.0, 34.0], to: [30.0, 60.0]}  # back wall of room A2c
  # ---- Block B2: x 43.6..84.0, y 34.0..60.0: THE RAILING HALL (doors only in its south part, see the railings)
  - {from: [43.6, 34.0], to: [84.0, 34.0], doors: [{at: 8.4, width: 1.2}, {at: 28.4, width: 1.5}]}  # south side (doors at x = 52.0, 72.0)
  - {from: [43.6, 60.0], to: [84.0, 60.0]}  # north side
  - {from: [43.6, 34.0], to: [43.6, 60.0], doors: [{at: 5.0, width: 1.2}]}  # west side (doors at y = 39.0)
  - {from: [84.0, 34.0], to: [84.0, 60.0], doors: [{at: 7.0, width: 1.2}]}  # east side (doors at y = 41.0)
  # ---- Block C2: x 86.8..126.8, y 34.0..60.0: three offices on H1
  - {from: [86.8, 34.0], to: [126.8, 34.0], doors: [{at: 6.7, width: 1.2}, {at: 20.1, width: 1.2}, {at: 33.4, width: 1.2}]}  # south side (doors at x = 93.5, 106.9, 120.2)
  - {from: [86.8, 60.0], to: [126.8, 60.0]}  # north side
  - {from: [86.8, 34.0], to: [86.8, 60.0]}  # west side
  - {from: [126.8, 34.0], to: [126.8, 60.0]}  # east side
  - {from: [86.8, 44.0], to: [126.8, 44.0]}  # back wall of the offices
  - {from: [100.2, 34.0], to: [100.2, 44.0]}  # office C2a | C2b
  - {from: [113.6, 34.0], to: [113.6, 44.0]}  # office C2b | C2c
  # ---- Block A3: x 3.0..40.0, y 63.2..85.0: two meeting rooms on H2
  - {from: [3.0, 63.2], to: [40.0, 63.2], doors: [{at: 9.0, width: 1.2}, {at: 28.0, width: 1.2}]}  # south side (doors at x = 12.0, 31.0)
  - {from: [3.0, 85.0], to: [40.0, 85.0]}  # north side
  - {from: [3.0, 63.2], to: [3.0, 85.0]}  # west side
  - {from: [40.0, 63.2], to: [40.0, 85.0]}  # east side
  - {from: [3.0, 73.0], to: [40.0, 73.0]}  # back wall of the meeting rooms
  - {from: [21.5, 63.2], to: [21.5, 73.0]}  # room A3a | A3b
  # ---- Block B3: x 43.6..84.0, y 63.2..85.0: one through-room joining V1 and H3
  - {from: [43.6, 63.2], to: [84.0, 63.2]}  # south side
  - {from: [43.6, 85.0], to: [84.0, 85.0], doors: [{at: 6.4, width: 1.2}]}  # north side (doors at x = 50.0)
  - {from: [43.6, 63.2], to: [43.6, 85.0], doors: [{at: 6.8, width: 1.2}]}  # west side (doors at y = 70.0)
  - {from: [84.0, 63.2], to: [84.0, 85.0]}  # east side
  - {from: [56.0, 63.2], to: [56.0, 85.0]}  # back wall of room B3a
  # ---- Block C3: x 86.8..126.8, y 63.2..85.0: two rooms on H3
  - {from: [86.8, 63.2], to: [126.8, 63.2]}  # south side
  - {from: [86.8, 85.0], to: [126.8, 85.0], doors: [{at: 9.2, width: 1.2}, {at: 30.2, width: 1.2}]}  # north side (doors at x = 96.0, 117.0)
  - {from: [86.8, 63.2], to: [86.8, 85.0]}  # west side
  - {from: [126.8, 63.2], to: [126.8, 85.0]}  # east side
  - {from: [86.8, 75.0], to: [126.8, 75.0]}  # back wall of the rooms
  - {from: [106.8, 75.0], to: [106.8, 85.0]}  # room C3a | C3b
  # ---- North strip y 88..100: seven rooms along the exterior wall, doors onto H3.
  - {from: [0.0, 88.0], to: [130.0, 88.0], doors: [{at: 9.0, width: 1.2}, {at: 27.0, width: 1.2}, {at: 45.0, width: 1.2}, {at: 63.0, width: 1.2}, {at: 81.0, width: 1.2}, {at: 100.0, width: 1.2}, {at: 120.0, width: 1.2}]}  # south side (doors at x = 9.0, 27.0, 45.0, 63.0, 81.0, 100.0, 120.0)
  - {from: [18.0, 88.0], to: [18.0, 100.0]}  # room N1 | N2
  - {from: [36.0, 88.0], to: [36.0, 100.0]}  # room N2 | N3
  - {from: [54.0, 88.0], to: [54.0, 100.0]}  # room N3 | N4
  - {from: [72.0, 88.0], to: [72.0, 100.0], doors: [{at: 6.0, width: 1.2}]}  # room N4 | N5, connecting door (doors at y = 94.0)
  - {from: [90.0, 88.0], to: [90.0, 100.0]}  # room N5 | N6
  - {from: [110.0, 88.0], to: [110.0, 100.0]}  # room N6 | N7
railings:
  # The railing hall B2. Posts every <= 1.2 m (the default spacing), 1.1 m high; rails at 0.35 m
  # and 1.0 m above the floor.
  # Main railing: from the west wall's inner face to x = 82.36 (end post edge at 82.4), leaving a
  # 1.5 m gap to the east wall's inner face at x = 83.9.
  - {from: [43.7, 50.0], to: [82.36, 50.0], rails: [0.35, 1.0]}
  # Back part: a railing from the main railing north to y = 56; its west side is reached through
  # the 3.9 m gap between its end and the north wall.
  - {from: [72.0, 50.0], to: [72.0, 56.0], rails: [0.35, 1.0]}
  # South part: a short divider from the south wall; open (5.9 m) towards the main railing.
  - {from: [62.0, 34.1], to: [62.0, 44.0], rails: [0.35, 1.0]}
shrubs:
  # Planters in the railing hall: two in the back part, one in the south part.
  - {kind: shrub, center: [58.0, 54.0], radius: 0.6, height: 0.5}
  - {kind: shrub, center: [77.0, 56.0], radius: 0.5, height: 0.45}
  - {kind: shrub, center: [75.0, 44.0], radius: 0.6, height: 0.5}
  # Cones: one in the hall's south part, one in the main corridor H1 (2.4 m left to pass), one in
  # the middle of V1 (1.45 m left on either side).
  - {kind: cone, center: [55.0, 40.0], radius: 0.3, height: 0.6}
  - {kind: cone, center: [60.0, 31.2], radius: 0.3, height: 0.6}
  - {kind: cone, center: [41.8, 20.0], radius: 0.25, height: 0.5}
steps:
  # 0.4 m (twice the step limit): the robot cannot climb them.
  - {min: [44.5, 53.0], max: [50.5, 58.0], height: 0.4}  # stage, hall back part (west side)
  - {min: [66.0, 7.0], max: [74.0, 11.1], height: 0.4}   # loading dock against store B1s's back wall
ditches:
  # Inspection pit in workshop B1a, 1 m deep (its bottom, 0.2 m thick, lies above bounds.min.z).
  - {min: [47.0, 23.0], max: [53.0, 26.0], depth: 1.0}
