image: plan_grid_above_maxval.pgm
resolution: 0.25
origin: [0.0, 0.0, 0.0]
