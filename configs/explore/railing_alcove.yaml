# Exploration of the railing alcove (configs/worlds/railing_alcove.yaml): the railing room with
# an alcove behind the railing that no pose in front of it sees, so observed coverage shows
# whether the robot drove around the railing. Settings: graphgain's defaults (DSVP indoor; every
# key and its default: docs/configuration.md).
world: ../worlds/railing_alcove.yaml
seed: 1
gain:
  method: graph     # graph | unknown
  ranking:
    # Density term off: docs/decisions/0001-density-term-off.md
    density_coeff: 0.0
