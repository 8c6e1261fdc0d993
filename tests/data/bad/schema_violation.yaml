# rate_hz must be a number.
component: BadSchemaViolation
rate_hz: fast
initial: A
states:
  A: {}
