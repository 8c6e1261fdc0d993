# yaml-language-server: $schema=../schemas/behavior.schema.json
# Game: the Player under the league's rules. GameState says what the GameController wants;
# INITIAL and FINISHED stand still, READY walks to the kick-off position, SET stands and watches
# the ball, PLAYING plays (after the other team's kick-off only once the ball moved or 10 s
# passed), a penalised robot stands still and, back at the side line, walks in looking for the
# ball and the goals before it plays again.
#
# It starts in Playing: a robot that hears no GameController plays, as SPL robots do (GameState
# says playing then), and with one the first control message moves it within a cycle.
component: Game
rate_hz: 100
params:
  our_kickoff_x: {type: number, default: -0.3, min: -3, max: 0, doc: "m: behind the ball when we kick off"}
  their_kickoff_x: {type: number, default: -1.0, min: -3, max: -0.7, doc: "m: outside the centre circle (0.6 m) when they do"}
  kickoff_wait_s: {type: number, default: 10, min: 0, max: 30, doc: "after their kick-off, play once the ball moved or this passed"}
  ball_moved_m: {type: number, default: 0.2, min: 0.05, max: 2}
  reenter_s: {type: number, default: 5, min: 0, max: 30, doc: "walking in from the side line after a penalty"}
vars:
  ref_seen: {type: bool, default: false, doc: "their kick-off: the ball has been seen since it began"}
  ref_x: {type: number, default: 0, doc: "m: where the ball was first seen then (robot frame; the robot stands)"}
  ref_y: {type: number, default: 0}
  moved: {type: bool, default: false, doc: "their kick-off: the ball has moved from there"}
lua: |
  function ball_placed() return Perception.ball_visible and Perception.ball_ground_valid end
  function moved_from_ref()
    local dx, dy = Perception.ball_ground_x - ref_x, Perception.ball_ground_y - ref_y
    return dx * dx + dy * dy > params.ball_moved_m ^ 2
  end
  function kickoff_x()
    return GameState.kicking == 'theirs' and params.their_kickoff_x or params.our_kickoff_x
  end
  -- The GameController's state, unless penalised (which holds until the penalty ends).
  function wants(s)
    return not GameState.penalised and GameState.state == s
  end
outputs:
  kickoff_ball_moved: {type: bool, value: "state == 'WaitKickoff' and moved"}
initial: Playing
any:
  - {to: Penalised, when: "GameState.penalised"}
  - {to: Initial, when: "wants('initial') or wants('standby')"}
  - {to: Finished, when: "wants('finished')"}
  - {to: Ready, when: "wants('ready') and state ~= 'GetUp'"}
  - {to: Set, when: "wants('set')"}
states:
  Initial:
    activate:
      GameState: {}
      Inertial: {}
      Body: {v: 0, w: 0}
      Head: {mode: position, pan_deg: 0, tilt_deg: 0}
    transitions:
      - {to: Playing, when: "wants('playing')"}
  Finished:
    activate:
      GameState: {}
      Inertial: {}
      Body: {v: 0, w: 0}
      Head: {mode: position, pan_deg: 0, tilt_deg: 0}
    transitions:
      - {to: Playing, when: "wants('playing')"}
  Ready:
    # To the kick-off position: the pose comes from the goals the head scans for.
    activate:
      GameState: {}
      Inertial: {}
      ScanGoals: {}
      WalkToPose: {x: "kickoff_x()", y: 0, theta_deg: 0}
    transitions:
      - {to: GetUp, when: "Inertial.fallen", for: 0.3}
      - {to: Playing, when: "wants('playing')"}
  GetUp:
    activate:
      GameState: {}
      Inertial: {}
      FixMove: {movement: "Inertial.fallen_front and 'getup_front' or 'getup_back'", $restart: true}
    transitions:
      - {to: Ready, when: "FixMove.done and not Inertial.fallen"}
      - {to: GetUp, when: "FixMove.phase == 'failed' or (FixMove.done and Inertial.fallen)"}
  Set:
    # No walking in SET: stand and keep the ball in view for the kick-off.
    activate:
      GameState: {}
      Inertial: {}
      Body: {v: 0, w: 0}
      WatchBall: {}
    transitions:
      - {to: WaitKickoff, when: "wants('playing') and GameState.kicking == 'theirs'"}
      - {to: Playing, when: "wants('playing')"}
  WaitKickoff:
    # Their kick-off: the ball is theirs until it moved or the hold is over.
    activate:
      GameState: {}
      Inertial: {}
      Perception: {stimulus: ball}
      Body: {v: 0, w: 0}
      WatchBall: {}
    on_enter: [{set: ref_seen, to: false}, {set: moved, to: false}]
    transitions:
      - {to: Playing, when: "moved or state_time >= params.kickoff_wait_s"}
      # Every other step: the first sight of the ball is the reference; any later one may move it.
      - when: "ball_placed()"
        do:
          - {set: moved, to: "moved or (ref_seen and moved_from_ref())"}
          - {set: ref_x, to: "ref_seen and ref_x or Perception.ball_ground_x"}
          - {set: ref_y, to: "ref_seen and ref_y or Perception.ball_ground_y"}
          - {set: ref_seen, to: true}
  Playing:
    activate:
      GameState: {}
      Player: {}
  Penalised:
    # Taken off the field: stand still until the penalty is over.
    activate:
      GameState: {}
      Inertial: {}
      Body: {v: 0, w: 0}
      Head: {mode: position, pan_deg: 0, tilt_deg: 0}
    transitions:
      - {to: Reenter, when: "not GameState.penalised and GameState.state == 'playing'"}
  Reenter:
    # Back at the side line, facing the field: walk in looking for the ball and the goals.
    activate:
      GameState: {}
      Inertial: {}
      ScanGoals: {look_for: everything}
      Body: {v: 1, w: 0}
    transitions:
      - {to: Playing, when: "state_time >= params.reenter_s"}
