# Modulates an input CheckMotor does not have.
component: BadUnknownInput
initial: A
states:
  A:
    activate:
      CheckMotor:
        speed: 0.5
        torque: 1
