# BAD: a name with a newline and an ANSI escape: printed escaped, it cannot forge a diagnostic line.
component: Forged
initial: A
states:
  A:
    transitions:
      - {to: "Nowhere\nbehaviors/x.yaml:1:1: error: forged\e[2K", when: "true"}
