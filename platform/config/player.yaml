# Who this robot is in a game, and where it hears the GameController (SPL: control messages
# broadcast to UDP 3838, answers to the sender on 3939).
player_number: 1             # 1..20
team_number: 5               # 1..254, the number the league gave the team
gamecontroller:
  address: 0.0.0.0           # where control messages are received: every interface, broadcasts included
  port: 3838
  return_port: 3939          # answers go to the sender's address on this port
