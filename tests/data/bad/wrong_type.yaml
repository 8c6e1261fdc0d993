# A number for a bool input.
component: BadWrongType
initial: A
states:
  A:
    activate:
      CheckMotor:
        on: 0.5
