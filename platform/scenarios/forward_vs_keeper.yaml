# The forward against the goalkeeper (issue 19): red's forward kicks off from its own half towards
# the sky-blue goal (+x), which blue's keeper (behaviors/keeper.yaml) guards from its line.
#   build/activa sim --scenario platform/scenarios/forward_vs_keeper.yaml --seed N --speed 0 --manager off
seed: 1
duration: 180
robots:
  - {name: forward, team: red, role: forward, x: -1.0, y: 0.0, theta: 0.0, head_pitch: 0.35}
  - {name: keeper, team: blue, role: keeper, x: 2.65, y: 0.0, theta: 3.14159, head_pitch: 0.35}
ball: {x: 0.0, y: 0.0}
