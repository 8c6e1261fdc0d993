# Paper Fig. 31: the robot faces the sky-blue net with the ball at its feet: a front kick.
seed: 6
duration: 20
robot: {x: 0.3, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.3}
ball: {x: 0.6, y: 0.0}
events: []
