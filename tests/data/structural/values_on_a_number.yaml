# expect 4:13 params.p.type must be enum where values: is given
component: V
params:
  p: {type: number, values: [a]}
initial: A
states:
  A: {}
