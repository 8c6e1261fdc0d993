# BAD: a Latin-1 byte (not UTF-8).
component: Café
initial: A
states: {A: {}}
