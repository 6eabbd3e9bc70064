# A world with a misspelt key: `graphgain world` must name it and exit non-zero.
bounds: {min: [0, 0, -1], max: [5, 5, 3]}
start: {x: 2.5, y: 2.5}
wals: []
