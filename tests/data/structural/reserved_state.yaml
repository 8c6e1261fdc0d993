# expect 4:3 outputs.state is reserved: every state machine has the outputs state and state_time
component: R
outputs:
  state: "1"
initial: A
states:
  A: {}
