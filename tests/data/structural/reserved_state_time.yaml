# expect 4:3 outputs.state_time is reserved
component: R
outputs:
  state_time: {type: bool, value: "true"}
initial: A
states:
  A: {}
