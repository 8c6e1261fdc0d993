player_number: 2
team_number: 5
gamecontroller:
  adress: 10.0.0.1
  port: 3838
