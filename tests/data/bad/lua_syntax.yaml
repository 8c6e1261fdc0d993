# The guard is not a Lua expression.
component: BadLuaSyntax
initial: A
states:
  A:
    activate:
      CheckSensor: {}
    transitions:
      - to: A
        when: CheckSensor.x >
