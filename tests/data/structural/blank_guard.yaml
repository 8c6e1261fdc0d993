# expect 6:33 states.A.transitions[0].when must not be empty
component: W
initial: A
states:
  A:
    transitions: [{to: A, when: "   "}]
