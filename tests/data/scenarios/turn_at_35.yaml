# Paper Fig. 30: the ball lies ahead and a little to the left; walking straight at it, the
# bearing grows until the head's pan passes 35 degrees, and FollowBall turns.
seed: 4
duration: 12
robot: {x: -1.5, y: 0.0, theta: 0.0, head_yaw: 0.2, head_pitch: 0.0}
ball: {x: -0.4, y: 0.3}
events: []
