seed: 2
duration: .inf
