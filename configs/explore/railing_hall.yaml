# Exploration of the railing hall (configs/worlds/railing_hall.yaml): the Graph Gain paper's
# failure case (f, i) of Unknown Gain, space seen through a railing whose way around lies
# outside the sliding window. Settings: graphgain's defaults (every key and its default:
# docs/configuration.md, or `graphgain explore --config <file> --print-config`).
world: ../worlds/railing_hall.yaml
seed: 1
gain:
  method: graph     # graph | unknown
