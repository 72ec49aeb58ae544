image: ../../../examples/data/planning_map.pgm
resolution: 0.25
origin: [0.0, 0.0, 0.0]
occupied_thresh: 0.3
free_thresh: 0.5
