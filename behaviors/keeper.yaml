# yaml-language-server: $schema=../schemas/behavior.schema.json
# Keeper: the goalkeeper, written only over the existing primitives (and Field, which says where
# the goals are). It stands on a line just in front of the goal it defends, facing the field,
# between the ball and the goal's centre; blocks a shot with a leg spread to the side the ball
# will pass (a fixed movement); clears a ball that comes close and slow by kicking it away;
# gets up when fallen; and walks back to its place after a clearance, a get-up or a push.
#
# Where it is: at the start, its place if the goals put it within placed_within_m of it (a keeper
# placed by hand); to get to its place (from elsewhere at the start, after a clearance or a
# get-up) WalkToPose's estimate, i.e. the pose Perception computes from the goal it faces (the far
# one: a keeper facing the field cannot see its own), carried between fixes by the walk it
# commands. On its line it
# side-steps with GoStraight and keeps its y by odometry (vars: the side-steps it commanded times
# the walk's sideways speed): a fix from the far goal, 5.6 m away, is now and then 0.25-0.6 m off
# sideways, which would walk it off the line, while the odometry drifts by the walk's slip (8 %)
# of the few decimetres it side-steps. Where the ball is: Perception's ground position (robot
# frame), turned into the field frame with that pose. The shot's velocity: differences of the
# ground position over `velocity_s` (robot frame; the keeper barely moves while guarding).
#
# Which goal is its own comes from `own_goal` (a colour) and the field config (Field), so a keeper
# of either team works at either end.
component: Keeper
rate_hz: 30
params:
  own_goal: {type: enum, values: [yellow, blue], default: yellow, doc: "the goal behind the keeper, which it defends"}
  line_offset_m: {type: number, default: 0.35, min: 0, max: 0.6, doc: "where it stands: this far in front of the goal line (the penalty area is 0.6 deep); further out narrows the angle, nearer gives more time"}
  body_cover_m: {type: number, default: 0.1, min: 0, max: 0.3, doc: "a ball passing this close to the body's centre is stopped by the body: no block"}
  step_reach_m: {type: number, default: 0.18, min: 0, max: 0.3, doc: "a ball passing within this (and beyond body_cover_m) is met by the short block (keeper_step_*), further out by the long one (keeper_block_*)"}
  block_within_s: {type: number, default: 0.7, min: 0.1, max: 3, doc: "block when the ball will reach the keeper's line within this"}
  shot_speed: {type: number, default: 0.3, min: 0.05, max: 5, doc: "m/s towards the keeper: a shot"}
  clear_distance_m: {type: number, default: 0.8, min: 0.2, max: 3, doc: "a slow ball nearer than this is cleared"}
  clear_speed: {type: number, default: 0.25, min: 0, max: 3, doc: "m/s: slower than this the ball is slow"}
  sidestep_mps: {type: number, default: 0.05, min: 0.01, max: 1, doc: "the walk's sideways speed at GoStraight.sideways 1 (walk.max_sideways, nao_v32.yaml): the odometry"}
  velocity_s: {type: number, default: 0.1, min: 0.03, max: 1, doc: "the ball's velocity is measured over at least this"}
  lost_after_s: {type: number, default: 1.0, min: 0.1, max: 10}
  placed_within_m: {type: number, default: 0.3, min: 0, max: 2, doc: "at the start, a pose this near its place means it was placed there (by hand, as a keeper may be): it guards from its place, since a pose from the far goal scatters by 0.1-0.15 m sideways"}
vars:
  bx: {type: number, default: 1.5, doc: "m: the ball's last ground position, robot frame, forward"}
  by: {type: number, default: 0, doc: "m: likewise, left"}
  ax: {type: number, default: 0, doc: "m: the ground position the velocity is measured from"}
  ay: {type: number, default: 0}
  at: {type: number, default: -1, doc: "s, state time of that position (< 0: none yet in this state)"}
  vx: {type: number, default: 0, doc: "m/s: the ball's velocity, robot frame (negative: towards the keeper)"}
  vy: {type: number, default: 0}
  target_y: {type: number, default: 0, doc: "m, field frame: the place on the keeper's line between ball and goal centre"}
  xk: {type: number, default: 0, doc: "m, field frame: the keeper's x on its line (from WalkToPose when it arrived)"}
  yk: {type: number, default: 0, doc: "m, field frame: the keeper's y, by odometry while guarding"}
  thk: {type: number, default: 0, doc: "deg, field frame: the keeper's heading (likewise)"}
  cmd: {type: number, default: 0, doc: "the side-step commanded, GoStraight.sideways"}
  odo_t: {type: number, default: 0, doc: "s, state time of the last odometry step"}
  side: {type: enum, values: [left, right], default: left, doc: "the side the shot passes, which the block covers"}
  cam: {type: enum, values: [top, bottom], default: top, doc: "top for a far ball (and the far goal), bottom for a near one"}
lua: |
  function goal_x() return params.own_goal == 'blue' and Field.blue_goal_x or Field.yellow_goal_x end
  -- +1 when the field lies towards +x from the goal.
  function out_sign() return goal_x() < 0 and 1 or -1 end
  function spot_x() return goal_x() + out_sign() * params.line_offset_m end
  function heading() return out_sign() > 0 and 0 or 180 end
  function ball_placed() return Perception.ball_visible and Perception.ball_ground_valid end
  function fresh() return ball_placed() and Perception.frame_fresh end
  function speed() return math.sqrt(vx * vx + vy * vy) end
  -- Where the shot crosses the keeper's line (robot frame y at x = 0), and in how long.
  function time_to_line() return vx < 0 and bx / -vx or 1e9 end
  function cross_y() return by + vy * math.min(time_to_line(), 10) end
  function shot()
    return at >= 0 and state_time > 0.3 and bx > 0 and vx < -params.shot_speed and time_to_line() < params.block_within_s
       and math.abs(cross_y()) < Field.goal_width
  end
  -- On the keeper's line, on the segment from the goal's centre to the ball (field frame).
  function place_y()
    local th = math.rad(thk)
    local fx = xk + math.cos(th) * bx - math.sin(th) * by
    local fy = yk + math.sin(th) * bx + math.cos(th) * by
    local depth = math.max(out_sign() * (fx - goal_x()), params.line_offset_m + 0.05)
    local lim = Field.goal_width / 2 - 0.15
    return math.max(-lim, math.min(lim, fy * params.line_offset_m / depth))
  end
  -- The side-step towards target_y (robot frame: left is +y facing +x, -y facing -x), stopping
  -- within 3 cm.
  function sidestep()
    local e = (target_y - yk) * out_sign()
    if math.abs(e) < 0.03 then return 0 end
    return math.max(-1, math.min(1, e / 0.1))
  end
  -- Velocity over at least velocity_s, smoothed: one frame's ground position is a few cm off.
  function vel(v, now, was)
    if at < 0 or state_time - at < params.velocity_s then return v end
    local raw = (now - was) / (state_time - at)
    return state_time - at > 0.5 and raw or 0.5 * v + 0.5 * raw
  end
  function moved() return at < 0 or state_time - at >= params.velocity_s end
  function camera()
    local d = math.sqrt(bx * bx + by * by)
    if cam == 'top' and d < 0.6 then return 'bottom' end
    if cam == 'bottom' and d > 0.9 then return 'top' end
    return cam
  end
  -- The head looks at where the ball was last seen on the ground: the top camera with the ball
  -- below the image's centre (the far goal then stays in view), the bottom one (mounted 40 deg
  -- down) centred on it.
  function look_pan() return math.deg(math.atan(by, bx)) end
  function look_tilt()
    local d = math.max(0.1, math.sqrt(bx * bx + by * by))
    if cam == 'top' then return math.deg(math.atan(0.51, d)) - 10 end
    return math.deg(math.atan(0.47, d)) - 40
  end
  -- Near enough to guard from here (the side-steps take it the rest of the way): a shot may come
  -- while WalkToPose settles to its tolerance on fixes that scatter by a few centimetres.
  function near_place()
    local turn = (WalkToPose.theta_deg - heading() + 180) % 360 - 180
    return WalkToPose.localised and WalkToPose.distance_m < 0.15 and math.abs(turn) < 10
  end
  -- The short block for a ball passing near the body, the long one further out.
  function block(side)
    return (math.abs(cross_y()) < params.step_reach_m and 'keeper_step_' or 'keeper_block_') .. side
  end
  function kick() return by >= 0 and 'kick_front_left' or 'kick_front_right' end
  -- Where the ball must lie for a front kick (motions/README.md), to align to.
  function align(axis)
    local v = axis == 1 and bx - 0.17 or by - (by >= 0 and 0.07 or -0.07)
    return math.max(-0.5, math.min(0.5, v))
  end
outputs:
  cross_y: "cross_y()"
  ball_vx: "vx"
  target_y: "target_y"
initial: Start
any:
  - {to: Fallen, when: "Inertial.fallen", for: 0.3}
states:
  Start:
    # A second of poses from the goals: placed at its place, it guards from there; else it walks there.
    activate:
      Inertial: {}
      Field: {$role: provider}
      ScanGoals: {look_for: everything, pan_deg: 40, sweep_s: 2}
      WalkToPose: {x: "spot_x()", y: 0, theta_deg: "heading()", tolerance_m: 0.06, search_s: 6}
    transitions:
      - to: Guard
        when: "state_time > 1 and WalkToPose.localised and WalkToPose.distance_m < params.placed_within_m"
        do: [{set: xk, to: "spot_x()"}, {set: yk, to: 0}, {set: thk, to: "heading()"}, {set: target_y, to: 0}]
      - {to: Return, when: "state_time > 1 and WalkToPose.localised or state_time > 8"}
  Guard:
    activate:
      Inertial: {}
      Field: {$role: provider}
      Perception: {stimulus: everything, camera: "cam", $role: provider}
      Head: {mode: position, pan_deg: "look_pan()", tilt_deg: "look_tilt()"}
      GoStraight: {speed: 0, sideways: "cmd"}
    # A velocity from before (another state, the head swinging to the ball) is not this ball's.
    on_enter: [{set: at, to: -1}, {set: vx, to: 0}, {set: vy, to: 0}, {set: cmd, to: 0}, {set: odo_t, to: 0}]
    on_exit: [{set: cmd, to: 0}]
    transitions:
      - {to: Block, when: "shot() and math.abs(cross_y()) > params.body_cover_m",
         do: [{set: side, to: "cross_y() > 0 and 'left' or 'right'"}]}
      - {to: Clear, when: "ball_placed() and Perception.ball_distance < params.clear_distance_m and at >= 0 and speed() < params.clear_speed", for: 0.3}
      # Lost, or never seen since it came here (ball_age counts only from a first sighting).
      - {to: Search, when: "Perception.ball_age > params.lost_after_s or (at < 0 and state_time > params.lost_after_s)"}
      # Every step: the odometry of the last side-step, the ball if seen, the place, the next step.
      - when: "true"
        do:
          - {set: yk, to: "yk + out_sign() * cmd * params.sidestep_mps * (state_time - odo_t)"}
          - {set: odo_t, to: "state_time"}
          - {set: bx, to: "fresh() and Perception.ball_ground_x or bx"}
          - {set: by, to: "fresh() and Perception.ball_ground_y or by"}
          - {set: vx, to: "fresh() and moved() and vel(vx, bx, ax) or vx"}
          - {set: vy, to: "fresh() and moved() and vel(vy, by, ay) or vy"}
          - {set: ax, to: "fresh() and moved() and bx or ax"}
          - {set: ay, to: "fresh() and moved() and by or ay"}
          - {set: at, to: "fresh() and moved() and state_time or at"}
          - {set: target_y, to: "place_y()"}
          - {set: cam, to: "camera()"}
          - {set: cmd, to: "sidestep()"}
  Block:
    activate:
      Inertial: {}
      Perception: {stimulus: ball, camera: "cam"}
      Head: {mode: position, pan_deg: "look_pan()", tilt_deg: "look_tilt()"}
      FixMove: {movement: "block(side)"}
    transitions:
      - {to: Guard, when: "FixMove.done or FixMove.phase == 'failed'"}
  Search:
    # The ball is lost: scan with the head (both cameras) without leaving the place.
    activate:
      Inertial: {}
      Field: {$role: provider}
      Perception: {stimulus: everything, $role: provider}
      SearchBall: {turn: 0}
    transitions:
      - to: Guard
        when: "ball_placed()"
        for: 0.1
        do:
          - {set: bx, to: "Perception.ball_ground_x"}
          - {set: by, to: "Perception.ball_ground_y"}
          - {set: cam, to: "Perception.active_camera"}
  Clear:
    # Walk to the ball: turn to it when it is off to the side, else straight.
    activate:
      Inertial: {}
      Perception: {stimulus: ball, camera: "cam", $role: provider}
      Head: {mode: position, pan_deg: "look_pan()", tilt_deg: "look_tilt()"}
      Body: {v: "math.abs(look_pan()) < 20 and 1 or 0", w: "look_pan() > 0 and 0.6 or -0.6"}
    on_enter: [{set: cam, to: bottom}]
    transitions:
      - {to: Kick, when: "ball_placed() and Perception.ball_distance < 0.3",
         do: [{set: bx, to: "Perception.ball_ground_x"}, {set: by, to: "Perception.ball_ground_y"}]}
      - {to: Return, when: "Perception.ball_age > params.lost_after_s or state_time > 20"}
      - when: "ball_placed() and Perception.frame_fresh"
        do:
          - {set: bx, to: "Perception.ball_ground_x"}
          - {set: by, to: "Perception.ball_ground_y"}
          - {set: cam, to: "camera()"}
  Kick:
    activate:
      Inertial: {}
      Perception: {stimulus: ball, camera: bottom}
      Head: {mode: position, pan_deg: "look_pan()", tilt_deg: "look_tilt()"}
      FixMove: {movement: "kick()", align_x: "align(1)", align_y: "align(2)"}
    transitions:
      - {to: Return, when: "FixMove.done or FixMove.phase == 'failed'"}
  Return:
    # To the place on the line (at the start too): look for the goals (each gives a pose).
    activate:
      Inertial: {}
      Field: {$role: provider}
      ScanGoals: {look_for: everything, pan_deg: 40, sweep_s: 2}
      WalkToPose: {x: "spot_x()", y: 0, theta_deg: "heading()", tolerance_m: 0.06, search_s: 6}
    on_enter: [{set: cam, to: top}, {set: bx, to: 1.5}, {set: by, to: 0}]
    transitions:
      - to: Guard
        # A second of fixes first: one fix from the far goal may be 0.1-0.3 m off, several average out.
        when: "state_time > 1 and (WalkToPose.arrived or near_place() or (WalkToPose.localised and state_time > 30))"
        do:
          - {set: xk, to: "WalkToPose.x"}
          - {set: yk, to: "WalkToPose.y"}
          - {set: thk, to: "WalkToPose.theta_deg"}
          - {set: target_y, to: "WalkToPose.y"}
          # the ball if ScanGoals has it in view now, so that the head turns to it
          - {set: bx, to: "ball_placed() and Perception.ball_ground_x or bx"}
          - {set: by, to: "ball_placed() and Perception.ball_ground_y or by"}
  Fallen:
    activate:
      Inertial: {}
      FixMove: {movement: "Inertial.fallen_front and 'getup_front' or 'getup_back'", $restart: true}
    transitions:
      - {to: Return, when: "FixMove.done and not Inertial.fallen"}
      - {to: Fallen, when: "FixMove.phase == 'failed' or (FixMove.done and Inertial.fallen)"}
