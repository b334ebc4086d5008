# The table alone (e.g. the scene after an object was taken away).
table: {height: 0.75, centre: [0.6, 0.0], size: [1.2, 0.8]}
objects: []
