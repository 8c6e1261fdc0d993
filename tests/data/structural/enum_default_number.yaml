# expect 4:41 params.r.default must be a string, not a number (1)
component: V
params:
  r: {type: enum, values: [a], default: 1}
initial: A
states:
  A: {}
