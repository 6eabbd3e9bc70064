# Bad input: the start is inside the partition wall (x = 6).
world: explore_two_rooms.yaml
start: {x: 6.0, y: 3.5, yaw: 0.0}
