# Exploration of the narrow passage world (configs/worlds/narrow_passage.yaml): two open halls
# joined by a 1.1 m passage 10 m long, at graphgain's shipped settings (every key and its
# default: docs/configuration.md, or `graphgain explore --config <file> --print-config`).
world: ../worlds/narrow_passage.yaml
seed: 1
gain:
  method: graph     # graph | unknown
