# CheckMotor.speed is declared in [-1, 1].
component: BadOutOfRange
initial: A
states:
  A:
    activate:
      CheckMotor:
        speed: 2
