# expect 4:6 missing key 'type' in params.p
component: V
params:
  p: {values: [a]}
initial: A
states:
  A: {}
