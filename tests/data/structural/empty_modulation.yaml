# expect 6:36 states.A.activate.CheckMotor.speed must not be empty
component: W
initial: A
states:
  A:
    activate: {CheckMotor: {speed: ""}}
