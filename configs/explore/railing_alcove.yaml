# Exploration of the railing alcove (configs/worlds/railing_alcove.yaml): the railing room with
# an alcove behind the railing that no pose in front of it sees, so observed coverage shows
# whether the robot drove around the railing. Settings: graphgain's defaults (DSVP indoor; the
# railing room's file lists them).
world: ../worlds/railing_alcove.yaml
seed: 1
gain:
  method: graph     # graph | unknown
  ranking:
    # DSVP's node-density bonus exp(density_coeff * N) is off in every exploration config: the
    # RRG keeps 300-400 nodes in the window (DSVP caps its graph near 120), so in a room already
    # explored N reaches ~80 and e^8 outweighs any volumetric gain, and the robot lingered there
    # (default world, seed 2: 3.9 % observed after 400 s with it, 33.3 % without). The official
    # Graph Gain code comments the term out as well. The library default stays DSVP's 0.1.
    density_coeff: 0.0
