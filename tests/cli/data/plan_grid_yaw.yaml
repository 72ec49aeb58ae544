image: ../../../examples/data/planning_map.pgm
resolution: 0.25
origin: [0.0, 0.0, 0.5]
