# Bad input: a misspelt loop key.
world: explore_two_rooms.yaml
loop: {max_sped_mps: 1.0}
