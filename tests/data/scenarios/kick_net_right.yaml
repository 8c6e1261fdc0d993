# Paper Fig. 31: the robot faces the side line with the ball at its feet; the sky-blue net it
# attacks (+x) is to its right: a lateral kick with the right leg.
seed: 6
duration: 20
robot: {x: 2.0, y: -0.2, theta: 1.5708, head_yaw: 0.0, head_pitch: 0.3}
ball: {x: 2.0, y: 0.1}
events: []
