# No initial: the machine would not know where to start.
component: BadMissingInitial
states:
  A: {}
