# yaml-language-server: $schema=../schemas/behavior.schema.json
# FaceBall (paper 5.3): keep the ball centred in the image. The ball's normalised image position
# is the Head's velocity modulation: centred means still.
component: FaceBall
rate_hz: 30
doc: Head pan and tilt follow the ball's normalised x and y.
initial: Track
states:
  Track:
    activate:
      Perception: {stimulus: ball, $role: provider}  # read this cycle's detection
      Head:
        mode: velocity
        pan: "Perception.ball_visible and Perception.ball_x or 0"
        tilt: "Perception.ball_visible and Perception.ball_y or 0"
