image: ../../../examples/data/planning_map.pgm
resolution: 0.25
resolution: 0.5
origin: [0.0, 0.0, 0.0]
