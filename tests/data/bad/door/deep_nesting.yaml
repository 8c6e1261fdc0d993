# BAD: lists nested 40 deep.
component: Deep
initial: A
states: {A: {}}
doc: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]
