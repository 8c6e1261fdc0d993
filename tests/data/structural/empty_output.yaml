# expect 4:6 outputs.o must not be empty
component: W
outputs:
  o: ""
initial: A
states:
  A: {}
