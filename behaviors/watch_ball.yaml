# yaml-language-server: $schema=../schemas/behavior.schema.json
# WatchBall: stand and keep the ball in view, as a robot must in SET and while the other team
# kicks off: search with the head only (SearchBall never turns here), then track it.
component: WatchBall
rate_hz: 10
params:
  lost_after_s: {type: number, default: 1.0, min: 0.1, max: 10}
initial: Search
states:
  Search:
    activate:
      Perception: {stimulus: ball}
      SearchBall: {turn: 0}
    transitions:
      - {to: Track, when: "Perception.ball_visible", for: 0.1}
  Track:
    activate:
      Perception: {stimulus: ball}
      FaceBall: {}
    transitions:
      - {to: Search, when: "Perception.ball_age > params.lost_after_s"}
