seed: 2
robot: {x: .nan, y: 0}
