# The start lies inside a pillar: `graphgain world` must say so and exit non-zero.
bounds: {min: [0, 0, -1], max: [5, 5, 3]}
start: {x: 2.5, y: 2.5}
cylinders: [{center: [2.5, 2.5], radius: 0.5, height: 2.0}]
