# yaml-cpp would silently keep the first A.
component: BadDuplicateKey
initial: A
states:
  A: {}
  A:
    activate:
      CheckSensor: {}
