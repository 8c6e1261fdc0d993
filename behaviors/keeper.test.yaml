# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# Keeper: placed at its place in front of the goal of its colour (from Field: either end) or
# walked there, it guards it between ball and goal centre, side-stepping by odometry; a shot that will pass beside
# it within block_within_s is blocked on that side, one at its body is not; a slow ball close by is
# cleared; a lost ball is searched for in place; fallen, it gets up and walks back.
cases:
  - name: the yellow keeper placed in front of the yellow goal at -x guards from its place, facing +x
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0.5, WalkToPose: {localised: true, x: -2.7, y: 0.12, theta_deg: 1, distance_m: 0.13}}
    expect:
      - at: 0.5
        state: Start
        active:
          Inertial: {}
          Field: {}
          ScanGoals: {look_for: everything}
          WalkToPose: {x: "~ -2.65", y: 0, theta_deg: 0, tolerance_m: 0.06}
      - at: 1.1
        state: Guard
        vars: {xk: "~ -2.65", yk: 0, thk: 0, cam: top}
        active:
          Inertial: {}
          Field: {}
          Perception: {stimulus: everything, camera: top}
          Head: {mode: position, pan_deg: 0, tilt_deg: "~ 8.778"}
          GoStraight: {speed: 0, sideways: 0}
  - name: started away from its place it walks there, then guards from where WalkToPose says it is
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0.5, WalkToPose: {localised: true, x: -2.0, y: 0.5, theta_deg: 45, distance_m: 0.82}}
      - {at: 3, WalkToPose: {arrived: true, x: -2.66, y: 0.02, theta_deg: 1, distance_m: 0.02}}
    expect:
      - {at: 1.1, state: Return, active: {Inertial: {}, Field: {}, ScanGoals: {}, WalkToPose: {x: "~ -2.65", y: 0}}}
      - {at: 3.1, state: Guard, vars: {xk: -2.66, yk: 0.02, thk: 1}}
  - name: the blue keeper defends the blue goal, at -x too when the field says so
    params: {own_goal: blue}
    stubs:
      - {at: 0, Field: {yellow_goal_x: 3, blue_goal_x: -3, goal_width: 1.4}}
    expect:
      - {at: 0.2, state: Start, active: {Inertial: {}, Field: {}, ScanGoals: {}, WalkToPose: {x: "~ -2.65", theta_deg: 0}}}
  - name: the blue keeper at +x faces -x, and the ball to its left is on the field's right
    params: {own_goal: blue}
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: 2.65, y: 0, theta_deg: 180}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.5, ball_ground_y: 0.5, ball_distance: 1.58}}
    expect:
      # the ball at field (1.15, -0.5): 1.85 m out, so 0.35 / 1.85 of its -0.5 (-0.095, a little
      # more as it steps towards it), to its left
      - {at: 1.3, state: Guard, vars: {target_y: "< -0.09"}, active: {Inertial: {}, Field: {}, Perception: {}, Head: {}, GoStraight: {sideways: "> 0.8"}}}
  - name: it side-steps along its line after the ball, and knows where it is by what it stepped
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.0, ball_ground_y: -1.0, ball_distance: 1.41}}
    expect:
      # the ball 1.35 m out at y -1: its place is at -0.26, to the right
      - {at: 1.2, state: Guard, vars: {target_y: "< -0.259", cmd: -1}}
      # full side-steps (0.05 m/s) since 0.1 s
      - {at: 2.2, vars: {yk: "~ -0.055"}}
  - name: its place on the line stays within the goal
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 0.2, ball_ground_y: 3.0, ball_distance: 3.0}}
    expect:
      - {at: 1.3, state: Guard, vars: {target_y: "~ 0.55"}}  # capped 0.15 inside the post
  - name: a shot passing to its left is blocked with the left leg
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.45, ball_ground_y: 0.0, ball_distance: 1.45}}
      # 2 m/s towards the keeper, 0.4 m/s to its left: crosses its line at y 0.29 after 0.73 s
      - {at: 1.5, Perception: {ball_ground_x: 1.25, ball_ground_y: 0.04}}
      - {at: 1.6, Perception: {ball_ground_x: 1.05, ball_ground_y: 0.08}}
      - {at: 1.7, Perception: {ball_ground_x: 0.85, ball_ground_y: 0.12}}
      - {at: 1.8, Perception: {ball_ground_x: 0.65, ball_ground_y: 0.16}}
    expect:
      - {at: 1.45, state: Guard, vars: {vx: 0}}
      - at: 1.85
        state: Block
        vars: {side: left}
        active: {Inertial: {}, Perception: {stimulus: ball}, Head: {mode: position}, FixMove: {movement: keeper_block_left}}
        outputs: {cross_y: "> 0.1"}
  - name: the same shot to its right is blocked with the right leg
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.45, ball_ground_y: 0.0, ball_distance: 1.45}}
      - {at: 1.5, Perception: {ball_ground_x: 1.25, ball_ground_y: -0.04}}
      - {at: 1.6, Perception: {ball_ground_x: 1.05, ball_ground_y: -0.08}}
      - {at: 1.7, Perception: {ball_ground_x: 0.85, ball_ground_y: -0.12}}
      - {at: 1.8, Perception: {ball_ground_x: 0.65, ball_ground_y: -0.16}}
      - {at: 2, FixMove: {done: true}}
    expect:
      - {at: 1.85, state: Block, vars: {side: right}, active: {Inertial: {}, Perception: {}, Head: {}, FixMove: {movement: keeper_block_right}}}
      - {at: 2.05, state: Guard, vars: {vx: 0}}
  - name: a shot passing close to its left is met by the short block
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.45, ball_ground_y: 0.0, ball_distance: 1.45}}
      # 2 m/s towards the keeper, 0.2 m/s to its left: crosses its line at y 0.15
      - {at: 1.5, Perception: {ball_ground_x: 1.25, ball_ground_y: 0.02}}
      - {at: 1.6, Perception: {ball_ground_x: 1.05, ball_ground_y: 0.04}}
      - {at: 1.7, Perception: {ball_ground_x: 0.85, ball_ground_y: 0.06}}
      - {at: 1.8, Perception: {ball_ground_x: 0.65, ball_ground_y: 0.08}}
    expect:
      - {at: 1.85, state: Block, vars: {side: left}, outputs: {cross_y: "< 0.18"}, active: {Inertial: {}, Perception: {}, Head: {}, FixMove: {movement: keeper_step_left}}}
  - name: a shot at its body is left to the body
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 1.45, ball_ground_y: 0.0, ball_distance: 1.45}}
      - {at: 1.5, Perception: {ball_ground_x: 1.25}}
      - {at: 1.6, Perception: {ball_ground_x: 1.05}}
      - {at: 1.7, Perception: {ball_ground_x: 0.85}}
      - {at: 1.8, Perception: {ball_ground_x: 0.65}}
    expect:
      - {at: 1.95, state: Guard, vars: {vx: "< -1"}, outputs: {cross_y: "~ 0"}}
  - name: a slow ball close by is walked to and kicked away, then it goes back to its place
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 1.1, Perception: {ball_visible: true, ball_ground_valid: true, frame_fresh: true, ball_ground_x: 0.6, ball_ground_y: 0.1, ball_distance: 0.61}}
      - {at: 2.5, Perception: {ball_ground_x: 0.2, ball_ground_y: 0.05, ball_distance: 0.21}}
      - {at: 2.55, WalkToPose: {arrived: false}}
      - {at: 3.5, FixMove: {done: true}}
    expect:
      - {at: 1.2, state: Guard}
      - at: 1.6
        state: Clear
        active: {Inertial: {}, Perception: {stimulus: ball, camera: bottom}, Head: {mode: position}, Body: {v: 1, w: 0.6}}
      - {at: 2.6, state: Kick, active: {Inertial: {}, Perception: {camera: bottom}, Head: {}, FixMove: {movement: kick_front_left, align_x: "~ 0.03", align_y: "~ -0.02"}}}
      - {at: 3.6, state: Return, active: {Inertial: {}, Field: {}, ScanGoals: {look_for: everything}, WalkToPose: {x: "~ -2.65", y: 0, theta_deg: 0}}}
  - name: a lost ball is searched for with the head, in place
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0, WalkToPose: {arrived: true, localised: true, x: -2.65, y: 0, theta_deg: 0}}
      - {at: 0, Perception: {ball_age: 2}}
    expect:
      - {at: 1.2, state: Search, active: {Inertial: {}, Field: {}, Perception: {stimulus: everything}, SearchBall: {turn: 0}}}
  - name: fallen, it gets up and walks back to its place
    stubs:
      - {at: 0, Field: {yellow_goal_x: -3, blue_goal_x: 3, goal_width: 1.4}}
      - {at: 0.5, Inertial: {fallen: true, fallen_front: true}}
      - {at: 2, Inertial: {fallen: false}, FixMove: {done: true}}
    expect:
      - {at: 0.9, state: Fallen, active: {Inertial: {}, FixMove: {movement: getup_front}}}
      - {at: 2.1, state: Return}
