# gain is in 32nds from 1x (32) to ~8x (255)
bottom:
  gain: 300
