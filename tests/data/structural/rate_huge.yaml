# expect 3:10 rate_hz must be at most 10000
component: H
rate_hz: 1e300
initial: A
states:
  A: {}
