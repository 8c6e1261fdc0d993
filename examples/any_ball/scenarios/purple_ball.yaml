# The Any Ball Challenge (paper 7.4): a purple ball, a colour Perception was never calibrated
# for, 1.3 m ahead and to the left of the robot. Run with
#   build/activa sim --behaviors behaviors examples/any_ball --root AnyBallPlayer \
#     --scenario examples/any_ball/scenarios/purple_ball.yaml
seed: 2
duration: 30
robot: {x: -1.5, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.0}
ball: {x: -0.5, y: 0.8}
sim_config: sim_purple_ball.yaml
events: []
