# An opponent stands between ball and goal; after 30 s the forward is pushed over (falls on
# its front) and must get up; at 60 s the referee puts the ball back on the centre spot.
seed: 7
duration: 90
robot: {x: -2.0, y: 0.5, theta: -0.3, head_pitch: 0.3}
ball: {x: 0.5, y: -0.3, vx: 0.0, vy: 0.0}
events:
  - {t: 0.0, add_robot: {x: 1.8, y: 0.0, theta: 3.14159, team: blue}}
  - {t: 30.0, push: {direction: front}}
  - {t: 60.0, move_ball: {x: 0.0, y: 0.0}}
