classes: {}
detector:
  goal_min_density: -.inf
