# The other half of cycle_a.yaml.
component: CycleB
initial: B
states:
  B:
    activate:
      CycleA: {}
