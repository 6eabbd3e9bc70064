# Bad input: the world file does not exist.
world: no_such_world.yaml
