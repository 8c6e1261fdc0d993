# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# SearchBall (paper 5.5): three head sweeps with the robot still -- the bottom camera at tilt 0,
# the top camera at 12 degrees, the bottom camera looking down at 25 -- each from right to
# left or back; then the robot turns, a whole turn with the top camera, then one with the bottom.
# A ball likely far (first: far): the top camera first, then the bottom one, then the turn.
cases:
  - name: the cameras in order, then the turn
    expect:
      - at: 0.05
        state: HeadSearch
        active:
          Perception: {camera: bottom}
          Head: {mode: position, tilt_deg: 0, pan_deg: "< -90"}
      - at: 1.55
        active: {Perception: {camera: bottom}, Head: {pan_deg: "~ 0"}}
      - at: 2.95
        active: {Perception: {camera: bottom}, Head: {pan_deg: "> 90"}}
      - at: 4
        state: HeadSearch
        outputs: {sweeps: 1}
        active: {Perception: {camera: top}, Head: {tilt_deg: 12}}
      - at: 7
        outputs: {sweeps: 2}
        active: {Perception: {camera: bottom}, Head: {tilt_deg: 25}}
      - at: 9.5
        state: BodySearch
        active:
          Perception: {camera: top}
          Head: {tilt_deg: 12}
          Body: {v: 0, w: 1}
      - at: 23
        state: BodySearch
        active: {Perception: {camera: bottom}, Head: {tilt_deg: 0}, Body: {w: 1}}
  - name: the turn goes the way it is modulated
    params: {turn: -1, sweep_s: 1}
    expect:
      - at: 2.95
        state: HeadSearch
      - at: 3.05
        state: BodySearch
        active: {Perception: {}, Head: {}, Body: {v: 0, w: -1}}
  - name: a ball likely far is looked for with the top camera first, then the bottom one, then by turning
    params: {first: far}
    expect:
      - at: 0.05
        state: HeadSearch
        active: {Perception: {camera: top}, Head: {mode: position, tilt_deg: 12, pan_deg: "< -90"}}
      - at: 2.95
        state: HeadSearch
        active: {Perception: {camera: top}, Head: {pan_deg: "> 90"}}
      - at: 3.05
        state: HeadSearch
        active: {Perception: {camera: bottom}, Head: {tilt_deg: 0}}
      - at: 6.05
        state: BodySearch
        active: {Perception: {camera: top}, Head: {tilt_deg: 12}, Body: {v: 0, w: 1}}
  - name: a search from where the ball was lost starts its first sweep there, going left
    params: {from_deg: 0}
    expect:
      - at: 0.05
        state: HeadSearch
        active: {Perception: {camera: bottom}, Head: {mode: position, tilt_deg: 0, pan_deg: "~ 0"}}
      - at: 1.45
        active: {Perception: {camera: bottom}, Head: {pan_deg: "> 90"}}
  - name: turning, the head looks ahead of the turn, and a ball lost at the feet is looked for with the bottom camera first
    params: {turn: -1, turn_first: bottom}
    expect:
      - at: 9.5
        state: BodySearch
        active: {Perception: {camera: bottom}, Head: {tilt_deg: 0, pan_deg: -90}, Body: {v: 0, w: -1}}
      - at: 23
        state: BodySearch
        active: {Perception: {camera: top}, Head: {tilt_deg: 12, pan_deg: -90}, Body: {w: -1}}
