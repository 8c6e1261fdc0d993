# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# Player (paper 5.7): the kick is chosen from where SearchNet saw the net (Fig. 31) -- ahead: a
# front kick with the leg on the ball's side; at an angle: diagonal; to the side: lateral, with
# the leg on the net's side. Fallen: the get-up for the side it lies on.
cases:
  - name: the net ahead gives a front kick
    params: {orbit_up_to_deg: 0}  # no walking round the ball: kick from here
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_y: 0.03}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 8}}
    expect:
      - at: 0.15
        state: Approach
        active: {Inertial: {}, Perception: {stimulus: ball}, FollowBall: {}, Team: {chasing: true}}
      - at: 0.5
        state: SeekNet
        active: {Inertial: {}, SearchNet: {goal: blue}, Team: {chasing: true}}
      - at: 1.05
        state: Kick
        vars: {chosen: kick_front_left}
        outputs: {kick: kick_front_left}
        active: {Inertial: {}, Perception: {}, FaceBall: {}, FixMove: {movement: kick_front_left}, Team: {chasing: true}}
  - name: the net at an angle gives a diagonal kick
    params: {orbit_up_to_deg: 0}
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: -40}}
    expect:
      - at: 1.05
        state: Kick
        vars: {chosen: kick_diagonal_right}
        active: {Inertial: {}, Perception: {}, FaceBall: {}, FixMove: {movement: kick_diagonal_right}, Team: {chasing: true}}
  - name: the net to the side gives a lateral kick
    params: {orbit_up_to_deg: 0}
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 80}}
    expect:
      - at: 1.05
        state: Kick
        vars: {chosen: kick_lateral_left}
        outputs: {kick: kick_lateral_left}
  - name: the net at an angle is first walked round, towards it, max_orbits times at most
    params: {max_orbits: 2}
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 40}}
    expect:
      - at: 1.05
        state: Orbit
        vars: {orbit_pan: 40, orbits: 1}
        active: {Inertial: {}, Perception: {}, FaceBall: {}, Orbit: {direction: 1, radius_m: 0.25}, Team: {chasing: true}}
      # math.rad(40) / 0.2 = 3.5 s of orbit, then SeekNet again and a second orbit
      - at: 4.65
        state: Orbit
        vars: {orbits: 2}
      - at: 8.25
        state: Kick
        vars: {orbits: 2, chosen: kick_diagonal_left}
  - name: the search turns the way the ball was last seen, and looks near first where it was near
    stubs:
      - {at: 0.5, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 1, ball_bearing_deg: -30}}
      - {at: 1.5, Perception: {ball_visible: false, ball_age: 2}}
    expect:
      - at: 0.05
        state: LookForBall
        vars: {last_bearing: 1}
        active: {Inertial: {}, Perception: {}, SearchBall: {turn: 1, first: near}, Team: {chasing: false}}  # at the start: the paper's search, bottom camera first
      - at: 1.45
        state: Approach
        vars: {last_bearing: -30}
        outputs: {last_ball_bearing_deg: -30}
      - at: 1.55
        state: LookForBall
        active: {Inertial: {}, Perception: {}, SearchBall: {turn: -1, first: near}, Team: {chasing: false}}  # lost 1 m away
  - name: fallen on its front, it gets up with getup_front and looks for the ball again
    stubs:
      - {at: 1, Inertial: {fallen: true, fallen_front: true}}
      - {at: 3, Inertial: {fallen: false}, FixMove: {done: true}}
    expect:
      - at: 1.25
        state: LookForBall
      - at: 1.35
        state: Fallen
        active: {Inertial: {}, FixMove: {movement: getup_front}, Team: {chasing: false}}
      - at: 3.05
        state: LookForBall
  - name: fallen on its back, getup_back
    stubs:
      - {at: 0, Inertial: {fallen: true, fallen_front: false}}
    expect:
      - at: 0.35
        state: Fallen
        active: {Inertial: {}, FixMove: {movement: getup_back}, Team: {chasing: false}}
  # Where the robot stands: the net's sides seen in the scan, and SearchNet's pose.
  - name: the net's sides either side of straight ahead give a front kick, whatever the net's centre says
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2, ball_ground_y: -0.03}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 30, gap_valid: true, gap_left_deg: 20, gap_right_deg: -20}}
    expect:
      - at: 1.05
        state: Kick
        vars: {plan: shoot, chosen: kick_front_right}
  - name: the gap off to the right is walked round to, to its nearest direction inside the margin
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: -30, gap_valid: true, gap_left_deg: -10, gap_right_deg: -50}}
    expect:
      # aimed 0.45 of 0.8 m either side of the centre: -41.25 .. -18.75 deg, 6 deg inside that
      - at: 1.05
        state: Orbit
        vars: {plan: orbit, orbit_pan: "~ -24.75", orbits: 1}
        active: {Inertial: {}, Perception: {}, FaceBall: {}, Orbit: {direction: -1}, Team: {chasing: true}}
  - name: a goal too far to reach is kicked towards without walking round for a few degrees
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2, ball_ground_y: 0.02}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 3, gap_valid: true, gap_left_deg: 8, gap_right_deg: -2}}
    expect:
      - at: 1.05
        state: Kick
        vars: {plan: far, chosen: kick_front_left}
  - name: in a corner the gap seen from the ball is too narrow, so the ball is walked out in front of the goal
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2, ball_ground_y: 0}}
      # at (2.7, 1.8) facing -105 deg: the ball at (2.65, 1.61), the gap 7.2 deg wide; (2.2, 0) ahead
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 30, pose_valid: true, pose_x: 2.7, pose_y: 1.8, pose_theta_deg: -105}}
    expect:
      - at: 1.05
        state: Dribble
        vars: {plan: dribble, dribble_s: 12}
        active: {Inertial: {}, Perception: {stimulus: ball}, FollowBall: {}, Team: {chasing: true}}
      - at: 13.15
        state: Approach
  - name: the same corner, but the pose heading off the net's sides as seen is not used
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2, ball_ground_y: 0}}
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 0, gap_valid: true, gap_left_deg: 20, gap_right_deg: -20,
                            pose_valid: true, pose_x: 2.7, pose_y: 1.8, pose_theta_deg: -120}}
    expect:
      - at: 1.05
        state: Kick
        vars: {plan: shoot}
  - name: a teammate who would reach the ball sooner takes it; we watch until it is ours again
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 1.5}}
      - {at: 0.3, Team: {mate_has_ball: true}}
      - {at: 2.0, Team: {mate_has_ball: false}}
    expect:
      - at: 0.25
        state: Approach
        active: {Inertial: {}, Perception: {stimulus: ball}, FollowBall: {}, Team: {chasing: true}}
      - at: 1.0
        state: Support
        active: {Inertial: {}, WatchBall: {}, Team: {chasing: false}}
      - at: 3.2
        state: Approach
  - name: a ball beyond a kick's reach is carried towards the goal, straight on, until a kick reaches
    stubs:
      - {at: 0, Perception: {ball_visible: true, ball_ground_valid: true, ball_distance: 0.2, ball_ground_x: 0.2, ball_ground_y: 0}}
      # at (-1.5, 0) facing the goal: the ball at (-1.3, 0), 4.3 m from the goal's centre
      - {at: 1, SearchNet: {complete: true, net_found: true, net_pan_deg: 0, pose_valid: true, pose_x: -1.5, pose_y: 0, pose_theta_deg: 0}}
    expect:
      # (4.3 - 3.2 + 0.3) m at 0.1 m/s
      - at: 1.05
        state: Carry
        vars: {plan: carry, dribble_s: "~ 14"}
        active: {Inertial: {}, Perception: {stimulus: ball}, FaceBall: {}, GoStraight: {speed: 1, sideways: 0}, Team: {chasing: true}}
      - at: 14.95
        state: Carry
