# A straight shot from the penalty mark at the Keeper (build/activa sim --root Keeper --scenario
# THIS --speed 0 --manager off): the keeper stands 0.35 m in front of the yellow goal (-x), the ball
# lies on the mark (1.8 m from the goal line, field_spl2009.yaml) and at 3 s is shot at 2.5 m/s
# towards y = +0.00 on the goal line (centre). tests/player/keeper_test.cpp builds the same
# shots from the field config.
seed: 1
duration: 6
robot: {x: -2.65, y: 0.0, theta: 0.0, head_pitch: 0.3}
ball: {x: -1.2, y: 0.0}
events:
  - {t: 3.0, move_ball: {x: -1.2, y: 0.0, vx: -2.500, vy: 0.000}}
