# Exploration of the outdoor world (configs/worlds/outdoor.yaml): an 80 m x 80 m fenced field on
# gently sloped, noisy ground, at graphgain's shipped settings (every key and its default:
# docs/configuration.md, or `graphgain explore --config <file> --print-config`).
world: ../worlds/outdoor.yaml
seed: 1
gain:
  method: graph     # graph | unknown
