# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# SearchNet (paper 5.6): remember where the head looks, sweep the horizon for the goals with the
# top camera, note the net's bearing (Perception's, through the frame's camera pose), its sides
# when it is whole in the image and the goal-based poses, then bring the head back to the ball.
cases:
  - name: the net seen whole near the centre ends the sweep, and the head goes back to the ball
    stubs:
      - {at: 0, Head: {pan_deg: 30, tilt_deg: 15}}
      - {at: 1, Head: {pan_deg: -50}, Perception: {blue_goal_visible: true, blue_goal_x: 0.1, blue_goal_bearing_deg: -52.5, blue_goal_posts: true,
                                                   blue_goal_left_in: true, blue_goal_left_deg: -40, blue_goal_right_in: true, blue_goal_right_deg: -65}}
      - {at: 1.5, Perception: {blue_goal_visible: false}}
      - {at: 2, Head: {at_target: true}}
    expect:
      - at: 0.05
        state: Scanning
        vars: {saved_pan: 30, saved_tilt: 15, found: false, whole_seen: false}
        outputs: {gap_valid: false, pose_valid: false}
        active:
          Perception: {stimulus: goals, camera: top}
          Head: {mode: position, pan_deg: -110, tilt_deg: -5}
      - at: 0.95
        state: Scanning
        active: {Perception: {}, Head: {pan_deg: "~ -60.5"}}
      - at: 1.05
        state: Scanning
        vars: {found: true, centred: true, in_view: true, whole_seen: true}
        outputs: {net_found: true, net_pan_deg: -52.5, complete: false, gap_valid: true, gap_left_deg: -40, gap_right_deg: -65}
      - at: 1.15
        state: Recovering
        active:
          Perception: {stimulus: ball, camera: bottom}
          Head: {mode: position, pan_deg: 30, tilt_deg: 15}
      - at: 2.05
        state: Done
        outputs: {complete: true, net_found: true, net_pan_deg: -52.5, gap_valid: true}
  - name: a net at the image border keeps being looked at; our own goal is noted on the way
    params: {goal: yellow}
    stubs:
      - {at: 0.5, Perception: {blue_goal_visible: true, blue_goal_x: -0.5, blue_goal_bearing_deg: 50}, Head: {pan_deg: 40}}
      - {at: 1, Perception: {blue_goal_visible: false, yellow_goal_visible: true, yellow_goal_x: 0.8, yellow_goal_bearing_deg: 30}}
      - {at: 2, Perception: {yellow_goal_x: 0.4, yellow_goal_bearing_deg: 35}}
    expect:
      - at: 0.55
        vars: {own_seen: true, found: false}
        outputs: {own_goal_seen: true, own_goal_pan_deg: 50}
      - at: 1.05
        state: Scanning
        vars: {found: true, centred: false, in_view: true}
        outputs: {net_pan_deg: 30}
      - at: 2.05
        outputs: {net_pan_deg: 35}
      # never whole, never centred: the sweep goes to its end
      - at: 3
        state: Scanning
      - at: 4.35
        state: Recovering
        outputs: {net_found: true, gap_valid: false}
  - name: a close net seen one post at a time gives its outermost sides, and the sweep goes on between the posts
    stubs:
      # the right post alone, nothing between the posts, the left one at the border, the left one
      # (the sweep turns the head left), then nothing
      - {at: 1, Perception: {blue_goal_visible: true, blue_goal_x: 0.1, blue_goal_bearing_deg: -30,
                             blue_goal_left_in: true, blue_goal_left_deg: -27, blue_goal_right_in: true, blue_goal_right_deg: -33}}
      - {at: 1.2, Perception: {blue_goal_visible: false}}
      - {at: 1.5, Perception: {blue_goal_visible: true, blue_goal_x: -0.9, blue_goal_bearing_deg: 10, blue_goal_left_in: false,
                               blue_goal_left_deg: 35, blue_goal_right_in: true, blue_goal_right_deg: -20}}
      - {at: 2, Perception: {blue_goal_x: 0.1, blue_goal_bearing_deg: 30, blue_goal_left_in: true, blue_goal_left_deg: 33,
                             blue_goal_right_in: true, blue_goal_right_deg: 27}}
      - {at: 2.5, Perception: {blue_goal_visible: false}}
    expect:
      - at: 1.05
        vars: {centred: true, left_seen: true, right_seen: true, left_pan: -27, right_pan: -33}
        outputs: {gap_valid: false}  # one post: not yet the goal's sides
      - at: 1.45
        state: Scanning
        vars: {in_view: false}
      - at: 1.55
        state: Scanning
        vars: {left_pan: -27, right_pan: -33}  # a side cut by the image border is not taken
      - at: 2.05
        state: Scanning
        vars: {left_pan: 33, right_pan: -33}
        outputs: {gap_valid: true, gap_left_deg: 33, gap_right_deg: -33}
      - at: 2.65
        state: Recovering
  - name: the goal-based poses of the scan are averaged, the heading across +-180
    stubs:
      - {at: 0.5, Perception: {pose_valid: true, pose_x: -1.0, pose_y: 0.5, pose_theta_deg: 170}}
      - {at: 0.6, Perception: {pose_x: -1.2, pose_y: 0.7, pose_theta_deg: -170}}
      - {at: 0.7, Perception: {pose_valid: false, pose_x: 2, pose_y: 2, pose_theta_deg: 0}}
    expect:
      - at: 0.45
        outputs: {pose_valid: false}
      - at: 0.55
        vars: {fixes: 1}
        outputs: {pose_valid: true, pose_x: -1.0, pose_y: 0.5, pose_theta_deg: 170}
      - at: 0.8
        vars: {fixes: 2}
        outputs: {pose_valid: true, pose_x: "~ -1.1", pose_y: "~ 0.6", pose_theta_deg: "~ 180"}
