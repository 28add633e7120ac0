# Synthetic hall for the guide (manava, drawn for the tests and the demo): a 30 m x 16 m hall,
# a wall at y = 9 m with a 1.5 m door (x 14.0-15.5 m) to an upper room, a pillar at
# x 19.5-20.5 m, y 3.8-5.2 m, and a partition in the upper room at x 6 m.
image: map.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
