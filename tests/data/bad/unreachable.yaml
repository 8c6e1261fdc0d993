# No transition leads to Orphan: a warning, not an error.
component: BadUnreachable
initial: A
states:
  A:
    activate:
      CheckSensor: {}
  Orphan:
    activate:
      CheckSensor: {}
