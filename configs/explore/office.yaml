# Exploration of the office (configs/worlds/office.yaml): 24 rooms behind standard 0.9 m doors,
# at graphgain's shipped settings, unchanged (every key and its default: docs/configuration.md,
# or `graphgain explore --config <file> --print-config`). The 0.3 m map passes the doors through
# the exact footprint (docs/decisions/0011-exact-footprint.md).
world: ../worlds/office.yaml
seed: 1
gain:
  method: graph     # graph | unknown
