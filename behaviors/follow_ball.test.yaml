# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# FollowBall (paper 5.4): walk straight while the head, facing the ball, is within 35 degrees;
# beyond that, stop and turn towards it until it is within 5 degrees again.
cases:
  - name: a ball ahead is followed walking straight
    stubs:
      - {at: 0, Head: {pan_deg: 20}}
    expect:
      - at: 1
        state: Straight
        outputs: {turning: false}
        active: {FaceBall: {}, Body: {v: 1, w: 0}}
  - name: beyond 35 degrees to the left it turns left, and walks on once the ball is ahead
    stubs:
      - {at: 0, Head: {pan_deg: 30}}
      - {at: 0.5, Head: {pan_deg: 36}}
      - {at: 1.5, Head: {pan_deg: 4}}
    expect:
      - at: 0.45
        state: Straight
      - at: 0.65
        state: Turn
        outputs: {turning: true}
        active: {FaceBall: {}, Body: {v: 0, w: 1}}
      - at: 1.65
        state: Straight
        active: {FaceBall: {}, Body: {v: 1, w: 0}}
  - name: beyond 35 degrees to the right it turns right
    stubs:
      - {at: 0, Head: {pan_deg: -50}}
    expect:
      - at: 0.2
        state: Turn
        active: {FaceBall: {}, Body: {v: 0, w: -1}}
  - name: the threshold is a param
    params: {turn_threshold_deg: 60}
    stubs:
      - {at: 0, Head: {pan_deg: -50}}
    expect:
      - at: 1
        state: Straight
