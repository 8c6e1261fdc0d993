# ObstacleStop's scenario: the robot walks along the field; after 3 s a blue robot appears
# 1.2 m in front of it. Run with
#   build/activa sim --behaviors behaviors examples/obstacle_stop --root ObstacleStop \
#     --scenario examples/obstacle_stop/scenarios/robot_ahead.yaml
seed: 1
duration: 20
robot: {x: -2.0, y: 0.0, theta: 0.0, head_pitch: 0.3}
ball: {x: -2.0, y: 1.5}
events:
  - {t: 3.0, add_robot: {x: -0.5, y: 0.0, theta: 3.14159, team: blue}}
