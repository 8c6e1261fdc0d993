# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# SearchNet (paper 5.6): remember where the head looks, sweep the horizon for the goals with the
# top camera, note the net's bearing (head pan plus its angle in the image), then bring the head
# back to the ball.
cases:
  - name: the net seen near the centre ends the sweep, and the head goes back to the ball
    stubs:
      - {at: 0, Head: {pan_deg: 30, tilt_deg: 15}}
      - {at: 1, Head: {pan_deg: -50}, Perception: {blue_goal_visible: true, blue_goal_x: 0.1}}
      - {at: 1.5, Perception: {blue_goal_visible: false}}
      - {at: 2, Head: {at_target: true}}
    expect:
      - at: 0.05
        state: Scanning
        vars: {saved_pan: 30, saved_tilt: 15, found: false}
        active:
          Perception: {stimulus: goals, camera: top}
          Head: {mode: position, pan_deg: -110, tilt_deg: -5}
      - at: 0.95
        state: Scanning
        active: {Perception: {}, Head: {pan_deg: "~ -60.5"}}
      - at: 1.05
        state: Scanning
        vars: {found: true, centred: true, in_view: true}
        # -50 - deg(atan(0.1 * tan(23.9 deg)))
        outputs: {net_found: true, net_pan_deg: "~ -52.537", complete: false}
      - at: 1.15
        state: Recovering
        active:
          Perception: {stimulus: ball, camera: bottom}
          Head: {mode: position, pan_deg: 30, tilt_deg: 15}
      - at: 2.05
        state: Done
        outputs: {complete: true, net_found: true, net_pan_deg: "~ -52.537"}
  - name: a net at the image border keeps being looked at; our own goal is noted on the way
    params: {goal: yellow}
    stubs:
      - {at: 0.5, Perception: {blue_goal_visible: true, blue_goal_x: -0.5}, Head: {pan_deg: 40}}
      - {at: 1, Perception: {blue_goal_visible: false, yellow_goal_visible: true, yellow_goal_x: 0.8}}
      - {at: 2, Perception: {yellow_goal_x: 0.4}}
    expect:
      - at: 0.55
        vars: {own_seen: true, found: false}
        outputs: {own_goal_seen: true, own_goal_pan_deg: "> 40"}
      - at: 1.05
        state: Scanning
        vars: {found: true, centred: false, in_view: true}
        outputs: {net_pan_deg: "< 40"}
      - at: 3
        state: Scanning
      - at: 4.35
        state: Recovering
        outputs: {net_found: true}
