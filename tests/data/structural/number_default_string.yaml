# expect 4:16 params.p.default must be a number, not a string ('x')
component: V
params:
  p: {default: "x"}
initial: A
states:
  A: {}
