# BAD: a second YAML document would be ignored.
component: Two
initial: A
states: {A: {}}
---
component: Three
