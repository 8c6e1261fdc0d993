# Three independent errors: all are reported, not just the first.
component: BadSeveral
initial: A
states:
  A:
    activate:
      CheckMotor:
        speed: 5
        mode: medium
    transitions:
      - to: Missing
        when: "true"
