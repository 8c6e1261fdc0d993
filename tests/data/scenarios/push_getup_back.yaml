# As push_getup.yaml, but the robot falls on its back: it must get up with getup_back.
seed: 9
duration: 30
robot: {x: -2.0, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.0}
ball: {x: -1.0, y: 0.1}
events:
  - {t: 5.0, push: {direction: back}}
