# The other team kicks off. At 55 s (3 s into PLAYING) their kicker plays the ball forward (a
# scripted move): the robot may play as soon as the ball moved, before the 10 s are over.
seed: 2
duration: 62
robot: {x: -1.2, y: 0.6, theta: 0.0}
ball: {x: 0.5, y: -1.0}
events:
  - {t: 55, move_ball: {x: 0.0, y: 0.0, vx: -0.6, vy: 0.3}}
game:
  kickoff: theirs
