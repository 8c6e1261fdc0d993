# A slow ball rolls up to the Keeper (build/activa sim --root Keeper --scenario THIS --speed 0
# --manager off): it stands 0.35 m in front of the yellow goal (-x); the ball, coming from its
# left front, stops about half a metre ahead of it. The keeper walks to it and kicks it away.
seed: 3
duration: 25
robot: {x: -2.65, y: 0.0, theta: 0.0, head_pitch: 0.3}
ball: {x: -1.8, y: 0.4, vx: -0.5, vy: -0.2}
