# Synthetic test map bundled with manava (generated, no external source): a 12 m x 14 m hall with
# two pillars (x 0.7-12.9 m), a 2.4 m wide 10 m long corridor (y 6.8-9.2 m), a 1.0 m door
# (y 7.5-8.5 m at x 23.1-23.3 m) into a 7 m x 8.6 m room. Used by tests and navigation_bench when
# the shared data is absent. ROS map_server format, trinary.
image: corridor_door_hall.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
