# The referee starts the game in PLAYING with the robot facing the opponent net, the ball at its
# feet (paper Fig. 31): it scores, the GameController goes to READY with the kick-off for the
# other team, and the robot must walk back to its own half, outside the centre circle.
seed: 6
duration: 80
robot: {x: 1.8, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.3}
ball: {x: 2.1, y: 0.0}
game:
  events:
    - {t: 0, state: playing}
