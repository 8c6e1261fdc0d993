classes: {}
detector:
  ball_min_density: nan
