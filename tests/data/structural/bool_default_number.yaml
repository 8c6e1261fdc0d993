# expect 4:28 params.p.default must be true/false, not a number (3)
component: V
params:
  p: {type: bool, default: 3}
initial: A
states:
  A: {}
