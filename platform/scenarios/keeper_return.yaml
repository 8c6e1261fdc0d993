# The Keeper starts off its line (build/activa sim --root Keeper --scenario THIS --speed 0
# --manager off), 0.65 m out and 0.5 m to the left of its place in front of the yellow goal (-x),
# turned 45 degrees, as after a get-up or a clearance; the ball lies still in front. It walks back
# to its place on the line (WalkToPose on the pose from the far goal) and faces the field again.
seed: 2
duration: 30
robot: {x: -2.0, y: 0.5, theta: 0.785, head_pitch: 0.3}
ball: {x: -1.0, y: 0.0}
