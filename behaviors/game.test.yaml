# yaml-language-server: $schema=../schemas/behavior-test.schema.json
# Game: the Player under the league's rules, as GameState reports the GameController.
cases:
  - name: their kick-off, the ball moves, the robot plays
    stubs:
      - {at: 0, GameState: {state: set, kicking: theirs}}
      - {at: 1, GameState: {state: playing}, Perception: {ball_visible: true, ball_ground_valid: true, ball_ground_x: 1, ball_ground_y: 0}}
      - {at: 3, Perception: {ball_ground_x: 0.7}}
    expect:
      - at: 0.5
        state: Set
        active: {GameState: {}, Inertial: {}, Body: {v: 0, w: 0}, WatchBall: {}}
      - at: 2
        state: WaitKickoff
        vars: {ref_seen: true, ref_x: 1, ref_y: 0, moved: false}
        outputs: {kickoff_ball_moved: false}
        active: {GameState: {}, Inertial: {}, Perception: {stimulus: ball}, Body: {v: 0, w: 0}, WatchBall: {}}
      - at: 3.005
        state: WaitKickoff
        vars: {moved: true}
        outputs: {kickoff_ball_moved: true}
      - at: 3.05
        state: Playing
        outputs: {kickoff_ball_moved: false}
        active: {GameState: {}, Player: {}}
  - name: their kick-off, the ball stays, the robot plays after the hold
    params: {kickoff_wait_s: 2}
    stubs:
      - {at: 0, GameState: {state: set, kicking: theirs}}
      - {at: 1, GameState: {state: playing}, Perception: {ball_visible: true, ball_ground_valid: true, ball_ground_x: 1}}
    expect:
      - at: 2.95
        state: WaitKickoff
        vars: {moved: false}
      - at: 3.05
        state: Playing
  - name: ready walks to the kick-off position, nearer the ball when the kick-off is ours
    stubs:
      - {at: 0, GameState: {state: ready, kicking: theirs}}
      - {at: 1, GameState: {kicking: ours}}
    expect:
      - at: 0.5
        state: Ready
        active: {GameState: {}, Inertial: {}, ScanGoals: {}, WalkToPose: {x: -1, y: 0, theta_deg: 0}}
      - at: 1.5
        active: {GameState: {}, Inertial: {}, ScanGoals: {}, WalkToPose: {x: -0.3}}
  - name: penalised, it stands; back, it walks in, then plays
    stubs:
      - {at: 0, GameState: {state: playing, penalised: true}}
      - {at: 1, GameState: {penalised: false}}
    expect:
      - at: 0.5
        state: Penalised
        active: {GameState: {}, Inertial: {}, Body: {v: 0, w: 0}, Head: {mode: position, pan_deg: 0, tilt_deg: 0}}
      - at: 1.5
        state: Reenter
        active: {GameState: {}, Inertial: {}, ScanGoals: {look_for: everything}, Body: {v: 1, w: 0}}
      - at: 6.05
        state: Playing
