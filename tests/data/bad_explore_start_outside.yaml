# Bad input: the start lies outside the world.
world: explore_two_rooms.yaml
start: {x: 50.0, y: 2.0, yaw: 0.0}
