# Exploration of the two-storey office (configs/worlds/office_two_storey.yaml): floors joined by an
# 8 degree ramp (the stair is impassable for this robot), at graphgain's shipped settings (every
# key and its default: docs/configuration.md, or `graphgain explore --config <file>
# --print-config`).
world: ../worlds/office_two_storey.yaml
seed: 1
gain:
  method: graph     # graph | unknown
loop:
  # The floor edges of the other levels are targets too (decision 0018): without them the robot
  # never climbs a ramp whose surface it saw only in the rings its rising beams draw.
  floor_frontiers: true
map:
  # A ray that passed below the floor beside a ramp's tread is the shadow of the tread's edge
  # where the tread below was seen within reach, not a drop (docs/map-and-terrain.md): without
  # it the robot stopped on the garage's first ramp in 3 runs of 5.
  step_shadows: true
