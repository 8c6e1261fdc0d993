# expect 6:46 states.A.transitions[0].for must be at most 86400, not a number (1e+12)
component: H
initial: A
states:
  A:
    transitions: [{to: A, when: "true", for: 1e12}]
