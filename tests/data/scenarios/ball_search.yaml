# Paper 7.3 (Fig. 29): the ball lies out of the bottom camera's reach, far to the robot's left.
# SearchBall sweeps with the bottom camera first (nothing), then with the top camera, which
# finds it; the player then approaches it.
seed: 3
duration: 15
robot: {x: -1.5, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.0}
ball: {x: -0.5, y: 1.5}
events: []
