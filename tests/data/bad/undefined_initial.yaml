# initial: names a state that does not exist.
component: BadUndefinedInitial
initial: Start
states:
  A: {}
