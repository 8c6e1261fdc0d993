# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# WatchBall: the robot stands (SET) and keeps the ball in view: search with the head only, track
# it once seen for 0.1 s, search again once it is lost for a second.
cases:
  - name: search, track, lose
    stubs:
      - {at: 1, Perception: {ball_visible: true}}
      - {at: 2, Perception: {ball_visible: false, ball_age: 0.5}}
      - {at: 3, Perception: {ball_age: 1.5}}
    expect:
      - at: 0.5
        state: Search
        active: {Perception: {stimulus: ball}, SearchBall: {turn: 0}}
      - at: 1.05
        state: Search
      - at: 1.15
        state: Track
        active: {Perception: {stimulus: ball}, FaceBall: {}}
      - at: 2.5
        state: Track
      - at: 3.05
        state: Search
