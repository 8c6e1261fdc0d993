# expect 4:27 params.m.values lists a value twice
component: D
params:
  m: {type: enum, values: [a, b, a], default: a}
initial: A
states:
  A: {}
