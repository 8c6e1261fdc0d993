# expect 6:40 $rate_hz must be at least 0.001
component: H
initial: A
states:
  A:
    activate: {CheckSensor: {$rate_hz: 1e-9}}
