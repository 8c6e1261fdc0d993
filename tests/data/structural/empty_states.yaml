# expect 4:1 states must be a mapping, not empty
component: E
initial: A
states:
