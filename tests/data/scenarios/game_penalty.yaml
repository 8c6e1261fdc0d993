# A half against the simulated GameController with a scripted penalty: pushing 8 s into
# PLAYING (60 s), for 20 s; then the robot comes back at the side line.
seed: 4
duration: 100
robot: {x: -1.5, y: -0.5, theta: 0.5}
ball: {x: 0.8, y: 0.5}
game:
  events:
    - {t: 60, penalise: {penalty: pushing, secs: 20}}
