# Push -> Fallen -> get-up -> play resumes: while walking to the ball the robot is pushed over
# onto its front; it gets up with getup_front and goes on playing.
seed: 8
duration: 30
robot: {x: -2.0, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.0}
ball: {x: -1.0, y: 0.1}
events:
  - {t: 5.0, push: {direction: front}}
