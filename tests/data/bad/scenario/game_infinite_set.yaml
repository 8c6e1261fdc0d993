duration: 10
game:
  set_s: .inf
