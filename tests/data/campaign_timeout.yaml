# A campaign whose only run cannot finish within its wall-clock limit: recorded as Timeout.
name: timeout
worlds: [../../configs/explore/railing_room.yaml]
methods: [graph]
seeds: [1]
timeout_s: 1.5
