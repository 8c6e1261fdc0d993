# expect 6:29 unknown key '$rate' in states.A.activate.CheckMotor (expected $rate_hz, $restart, $role or an input)
component: U
initial: A
states:
  A:
    activate: {CheckMotor: {$rate: 5, speed: 0.5}}
