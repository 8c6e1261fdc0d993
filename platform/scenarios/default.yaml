# The forward starts in its own half facing the sky-blue goal; the ball waits at the centre.
seed: 1
duration: 120
robot: {x: -1.5, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.35}
ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
events: []
