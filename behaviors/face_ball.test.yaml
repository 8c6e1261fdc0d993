# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# FaceBall turns the head towards the ball: the pan error is the ball's image x (+1 = the right
# edge), the tilt error its image y; without a ball the head holds still.
cases:
  - name: a ball on the right turns the head right, one below tilts it down
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_x: 0.6, ball_y: 0.3}}
    expect:
      - at: 0.1
        state: Track
        active:
          Perception: {stimulus: ball}
          Head: {mode: velocity, pan: "> 0", tilt: "> 0"}
  - name: a ball on the left turns it left
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_x: -0.4, ball_y: -0.2}}
    expect:
      - at: 0.1
        active:
          Perception: {}
          Head: {pan: -0.4, tilt: -0.2}
  - name: no ball, no head motion, whatever the last detection said
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_x: 0.8}}
      - {at: 0.5, Perception: {ball_visible: false}}
    expect:
      - at: 0.4
        active: {Perception: {}, Head: {pan: 0.8}}
      - at: 0.6
        active: {Perception: {}, Head: {pan: 0, tilt: 0}}
