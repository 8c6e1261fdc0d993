# expect 3:10 rate_hz must be at least 0.001, not a number (1e-12)
component: H
rate_hz: 1e-12
initial: A
states:
  A: {}
