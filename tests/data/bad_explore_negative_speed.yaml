# Bad input: a negative speed.
world: explore_two_rooms.yaml
loop: {max_speed_mps: -2.0}
