# Reads an output CheckSensor does not have.
component: BadUnknownOutput
initial: A
states:
  A:
    activate:
      CheckSensor: {}
    transitions:
      - to: A
        when: CheckSensor.distance > 0
