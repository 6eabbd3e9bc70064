# The exploration tests' run: the small two-room world with graphgain's defaults, except a short
# stall limit so that a broken loop fails fast.
world: explore_two_rooms.yaml
loop:
  stall_time_s: 120.0
  max_sim_time_s: 600.0
