# The ball moves across the field in front of the Keeper (build/activa sim --root Keeper
# --scenario THIS --speed 0 --manager off): 1.5 m out from the yellow goal line (-x), it steps
# 0.3 m to the keeper's left every 2 s, from y = -0.9 to +0.9, and stays there. The keeper
# side-steps along its line to stay between ball and goal centre: 0.35 / 1.5 of the ball's y,
# from -0.21 to +0.21 (tests/player/keeper_test.cpp checks it).
seed: 5
duration: 20
robot: {x: -2.65, y: 0.0, theta: 0.0, head_pitch: 0.3}
ball: {x: -1.5, y: -0.9}
events:
  - {t: 2.0, move_ball: {x: -1.5, y: -0.6}}
  - {t: 4.0, move_ball: {x: -1.5, y: -0.3}}
  - {t: 6.0, move_ball: {x: -1.5, y: 0.0}}
  - {t: 8.0, move_ball: {x: -1.5, y: 0.3}}
  - {t: 10.0, move_ball: {x: -1.5, y: 0.6}}
  - {t: 12.0, move_ball: {x: -1.5, y: 0.9}}
