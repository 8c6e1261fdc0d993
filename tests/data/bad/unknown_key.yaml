# A key the format does not have (a typo of outputs).
component: BadUnknownKey
ouputs:
  busy: "1"
initial: A
states:
  A: {}
