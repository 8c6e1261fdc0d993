# Not YAML: the flow mapping is never closed.
component: BadMalformed
initial: A
states:
  A: {activate: {CheckSensor: {}}
