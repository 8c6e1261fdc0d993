# The guard reads CheckSensor, which state A does not activate.
component: BadNotVisible
initial: A
states:
  A:
    activate:
      CheckMotor: {on: true}
    transitions:
      - to: B
        when: CheckSensor.seen
  B:
    activate:
      CheckSensor: {}
    transitions:
      - to: A
        when: not CheckSensor.seen
