# Two forwards per team in one world (`robots:`, platform/sim/scenario_robots.hpp). Red attacks +x
# (the sky-blue goal), blue attacks -x (the yellow goal): each robot localises in its own frame,
# +x towards the goal it attacks, and its Player's `goal` param is set to that goal's colour.
# Every robot has its own engine, log (OUT/robot-<name>/run.jsonl) and Manager (the --manager
# port plus its index in this list). A keeper is `role: keeper` (root Keeper, behaviors/keeper.yaml).
seed: 1
duration: 120
robots:
  - {name: red-1, team: red, role: forward, x: -1.0, y: 0.6, theta: 0.0, head_pitch: 0.35}
  - {name: red-2, team: red, role: forward, x: -2.0, y: -0.8, theta: 0.3, head_pitch: 0.35}
  - {name: blue-1, team: blue, role: forward, x: 1.0, y: -0.6, theta: 3.14, head_pitch: 0.35}
  - {name: blue-2, team: blue, role: forward, x: 2.0, y: 0.8, theta: -2.8, head_pitch: 0.35}
ball: {x: 0.0, y: 0.0}
