image: ../../../examples/data/planning_map.pgm
resolution: 0.25m
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
