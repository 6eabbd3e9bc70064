# A campaign whose second run the test kills with SIGSEGV while it explores (a crash): the run
# must become a row with status Crash, and the other run must be kept. A parameter sweep of two
# values makes the two experiments.
name: crash
worlds: [../../configs/explore/railing_room.yaml]
methods: [graph]
seeds: [1]
timeout_s: 600
sweep:
  loop.max_sim_time_s: [3.0, 1000.0]
