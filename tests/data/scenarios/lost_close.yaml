# Paper 7.5: the ball is far ahead, found with the top camera; approaching it, the top camera
# loses it below the image when it is close, and the search finds it again with the bottom one.
seed: 5
duration: 35
robot: {x: -2.0, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.0}
ball: {x: 0.2, y: 0.0}
events: []
