# A transition to a state the file does not define.
component: BadUndefinedState
initial: A
states:
  A:
    transitions:
      - to: Nowhere
        when: state_time > 1
