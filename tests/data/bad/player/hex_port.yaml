player_number: 1
team_number: 5
gamecontroller: {port: 0xEF6}
