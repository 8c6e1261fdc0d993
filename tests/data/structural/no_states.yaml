# expect 4:9 states needs at least 1 entry
component: E
initial: A
states: {}
