# yaml-language-server: $schema=../schemas/behavior.schema.json
# FollowBall (paper 5.4): walk to the ball FaceBall is tracking. Straight while the head looks
# roughly ahead; turn towards the ball once the pan passes the threshold.
component: FollowBall
rate_hz: 10
params:
  turn_threshold_deg: {type: number, default: 35, min: 0, max: 90, doc: "|head pan| beyond which the robot turns"}
  straight_threshold_deg: {type: number, default: 5, min: 0, max: 90, doc: "|head pan| below which it walks straight again"}
outputs:
  turning: {type: bool, value: "state == 'Turn'"}
initial: Straight
states:
  Straight:
    activate:
      FaceBall: {}
      Body: {v: 1, w: 0}
    transitions:
      - to: Turn
        when: "math.abs(Head.pan_deg) > params.turn_threshold_deg"
  Turn:
    activate:
      FaceBall: {}
      Body: {v: 0, w: "Head.pan_deg > 0 and 1 or -1"}
    transitions:
      - to: Straight
        when: "math.abs(Head.pan_deg) <= params.straight_threshold_deg"
