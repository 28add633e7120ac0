image: ../../../../data/maps/corridor_door_hall.pgm
resolution: 1e-9
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
