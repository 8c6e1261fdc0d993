# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# ScanGoals: the head sweeps the horizon with the top camera, starting ahead.
cases:
  - name: a triangle from ahead to the left, to the right and back
    expect:
      - at: 0.01
        state: Scan
        active:
          Perception: {stimulus: goals, camera: top}
          Head: {mode: position, pan_deg: "~ 0", tilt_deg: -5}
      - at: 2.01
        active: {Perception: {}, Head: {pan_deg: "~ 100"}}
      - at: 6.01
        active: {Perception: {}, Head: {pan_deg: "~ -100"}}
  - name: looking for everything (walking in after a penalty)
    params: {look_for: everything, pan_deg: 60}
    expect:
      - at: 1.01
        active: {Perception: {stimulus: everything, camera: top}, Head: {pan_deg: "~ 30"}}
