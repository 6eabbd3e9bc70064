# Exploration of the railing alcove (configs/worlds/railing_alcove.yaml): the railing room with
# an alcove behind the railing that no pose in front of it sees, so observed coverage shows
# whether the robot drove around the railing. Settings: graphgain's defaults (DSVP indoor; the
# railing room's file lists them).
world: ../worlds/railing_alcove.yaml
seed: 1
gain:
  method: graph     # graph | unknown
