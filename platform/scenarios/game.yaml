# A half against the simulated GameController: build/activa sim --scenario platform/scenarios/game.yaml
# The robot starts in its own half and walks to its kick-off position in READY; the other team
# kicks off. 18 s into PLAYING the robot is penalised for pushing (off the field for 45 s, back
# at the side line), and at 150 s the other team scores (READY again, our kick-off). The run
# ends 2 s after the two minutes of the half (its clock runs in PLAYING only).
seed: 7
duration: 600
robot: {x: -2.0, y: 1.0, theta: -0.5}
ball: {x: 0.5, y: -0.5}
game:
  half_s: 120
  kickoff: theirs
  events:
    - {t: 70, penalise: {penalty: pushing}}
    - {t: 150, goal: theirs}
