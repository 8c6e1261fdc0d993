# CycleA activates CycleB, which activates CycleA (see cycle_b.yaml): check them together.
component: CycleA
initial: A
states:
  A:
    activate:
      CycleB: {}
