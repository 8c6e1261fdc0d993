# yaml-language-server: $schema=../schemas/behavior.schema.json
# Player (paper 5.7): the forward. Find the ball, walk to it, look for the net, kick towards it;
# get up when fallen. SearchNet's scan also gives where the robot stands: the net's two sides
# (the gap between its posts) and, from a goal's posts, the robot's pose. The kick is then aimed
# inside the gap (not at the net's centre), the robot walks round the ball only as far as the
# nearest direction inside it, and a ball near the goal line outside the posts, where the gap
# seen from the ball is too narrow to hit, is walked through towards the front of the goal. A
# scan that saw neither leaves the choice to the net's bearing, as before.
# With teammates (Team: the team's messages), the one who would reach the ball sooner goes for
# it; the others stand and watch the ball (Support) until it is theirs again. Alone, Team has no
# teammates and nothing changes.
component: Player
rate_hz: 10
params:
  goal: {type: enum, values: [blue, yellow], default: blue, doc: "the net to score in"}
  kick_distance_m: {type: number, default: 0.3, min: 0.1, max: 1, doc: "ball distance at which to stop and seek the net"}
  front_kick_deg: {type: number, default: 15, min: 0, max: 90, doc: "net within this bearing: front kick"}
  orbit_up_to_deg: {type: number, default: 110, min: 0, max: 180, doc: "net further off than front_kick_deg but within this: walk round the ball to face it"}
  lost_after_s: {type: number, default: 1.0, min: 0.1, max: 10}
  goal_x: {type: number, default: 3.0, min: 1, max: 10, doc: "m, field frame: the goal line we attack (platform/config/field_spl2009.yaml)"}
  aim_half_width_m: {type: number, default: 0.45, min: 0.05, max: 2, doc: "aim this far either side of the goal's centre (posts at 0.7 + 0.05)"}
  aim_margin_deg: {type: number, default: 6, min: 0, max: 45, doc: "a front kick this far inside the gap's edges, as seen from the ball"}
  front_reach_m: {type: number, default: 3.2, min: 0.5, max: 10, doc: "a front kick reaches the goal from this far"}
  diagonal_reach_m: {type: number, default: 1.2, min: 0, max: 5, doc: "a diagonal kick (45 deg, +-15) from this far, inside the gap by 15 deg"}
  dribble_below_deg: {type: number, default: 8, min: 0, max: 90, doc: "a gap narrower than this, near the goal: walk the ball out in front of it"}
  pose_agrees_deg: {type: number, default: 12, min: 1, max: 90, doc: "a pose is used if it puts the net's sides within this of where the scan saw them"}
  max_orbits: {type: number, default: 3, min: 0, max: 10, doc: "walks round the ball between two approaches"}
  dribble_to_m: {type: number, default: 0.8, min: 0.2, max: 3, doc: "towards the point this far before the goal's centre"}
  carry_max_s: {type: number, default: 30, min: 0, max: 60, doc: "a ball beyond front_reach_m (by the pose) is walked towards the goal for up to this long rather than kicked there (0: kicked)"}
  carry_past_m: {type: number, default: 0.3, min: 0, max: 2, doc: "walked this far inside front_reach_m"}
  recheck_within_m: {type: number, default: 1.8, min: 0, max: 10, doc: "a goal nearer than this is scanned for again after a walk round (the net's sides seen from the robot, 0.3 m behind the ball and moved round it, are off by more than the margin)"}
  min_orbit_deg: {type: number, default: 5, min: 0, max: 45, doc: "a walk round the ball shorter than this is not made: the kick goes from here"}
vars:
  chosen: {type: enum, values: [kick_front_left, kick_front_right, kick_diagonal_left, kick_diagonal_right, kick_lateral_left, kick_lateral_right], default: kick_front_right, doc: "the kick chosen on leaving SeekNet"}
  last_bearing: {type: number, default: 1, doc: "deg: where the ball was last seen on the ground, left positive"}
  last_distance: {type: number, default: 0, doc: "m: how far the ball was last seen (near at the start, as the paper's search (Fig. 29); far after a kick)"}
  orbit_pan: {type: number, default: 0, doc: "deg: how far to walk round the ball (to the plan's direction, or the net's bearing)"}
  orbits: {type: number, default: 0, doc: "orbits since the last approach"}
  recheck: {type: bool, default: true, doc: "after this walk round, scan again before kicking"}
  plan: {type: enum, values: [bearing, far, shoot, orbit, dribble, carry], default: bearing, doc: "what where the robot stands said on leaving SeekNet (bearing: the scan did not tell)"}
  dribble_s: {type: number, default: 0, doc: "s: how long to walk the ball"}
lua: |
  -- Where the ball must lie for each kick (robot frame, m; motions/README.md), to align to.
  local spot = {
    kick_front_left = {0.17, 0.07}, kick_front_right = {0.17, -0.07},
    kick_diagonal_left = {0.13, 0.13}, kick_diagonal_right = {0.13, -0.13},
    kick_lateral_left = {0.12, 0.10}, kick_lateral_right = {0.12, -0.10},
  }
  local function wrap(d) return (d + 180) % 360 - 180 end
  -- Kick choice for a direction (deg, robot frame, left positive; paper Fig. 31): ahead -> front,
  -- at an angle -> diagonal, to the side -> lateral, with the leg on that side.
  local function kick_towards(pan)
    local a = math.abs(pan)
    if a < params.front_kick_deg + 10 then
      return Perception.ball_ground_y >= 0 and 'kick_front_left' or 'kick_front_right'
    end
    local side = pan > 0 and 'left' or 'right'
    if a < 65 then return 'kick_diagonal_' .. side end
    return 'kick_lateral_' .. side
  end
  -- The goal as the gap between two directions (robot frame, deg): lo on its right, width to
  -- the left, aim_half_width_m either side of its centre. The net's sides seen whole in the scan
  -- give it from where the robot stands; else, where the robot stands (SearchNet's pose) and the
  -- ball give it as seen from the ball. The pose also puts the ball on the field (x, y); its
  -- heading is the least sure of its parts (a post's distance a little off turns it about the
  -- goal), so with the sides seen the heading is the one that agrees with them.
  local goal_half_width = 0.8  -- m: to a post's outer side, which is the net's side in the image
  local function gap()
    local g
    if SearchNet.gap_valid then
      local width = wrap(SearchNet.gap_left_deg - SearchNet.gap_right_deg)
      if width > 0 then
        local aim = width * params.aim_half_width_m / goal_half_width
        g = {dist = goal_half_width / math.tan(math.rad(width / 2)), lo = wrap(SearchNet.gap_right_deg + (width - aim) / 2), width = aim}
      end
    end
    if not SearchNet.pose_valid then return g end
    local px, py = SearchNet.pose_x, SearchNet.pose_y
    local theta = SearchNet.pose_theta_deg
    if g then
      -- A pose that puts the posts' sides elsewhere than they were seen is off (seen: 1.6 m).
      local function off(side_y, seen) return math.abs(wrap(math.deg(math.atan(side_y - py, params.goal_x - px)) - theta - seen)) end
      if off(goal_half_width, SearchNet.gap_left_deg) > params.pose_agrees_deg or off(-goal_half_width, SearchNet.gap_right_deg) > params.pose_agrees_deg then
        return g
      end
      theta = wrap(math.deg(math.atan(-py, params.goal_x - px)) - (g.lo + g.width / 2))
    end
    local th = math.rad(theta)
    local bx, by = Perception.ball_ground_x, Perception.ball_ground_y
    local x = px + math.cos(th) * bx - math.sin(th) * by
    local y = py + math.sin(th) * bx + math.cos(th) * by
    local dx, w = math.max(params.goal_x - x, 0.05), params.aim_half_width_m
    local right, left = math.deg(math.atan(-w - y, dx)), math.deg(math.atan(w - y, dx))
    g = g or {lo = wrap(right - theta), width = left - right}
    g.x, g.y, g.theta, g.dist, g.ball_width = x, y, theta, math.sqrt(dx * dx + y * y), left - right
    return g
  end
  local function inside(g, d, margin)
    local off = wrap(d - g.lo)
    return off >= margin and off <= g.width - margin
  end
  -- The plan and its direction: far -> towards the gap's centre; shoot -> kick along the
  -- direction; orbit -> turn the robot's front to it (the nearest inside the gap); dribble (by
  -- the pose only) -> face the point in front of the goal and walk the ball there; carry (far, by
  -- the pose) -> face the gap's centre and walk the ball until a kick reaches: a kick from
  -- further stops short and the robot walks after it anyway, at the same 0.1 m/s but over the
  -- whole roll (about 3 m, 30 s) instead of only the part beyond the reach, and then searches
  -- for it, turns to it and scans again. Further round than orbit_up_to_deg it is kicked as
  -- before. bearing: the scan saw neither a pose nor the net's two sides.
  function decide()
    local g = Perception.ball_ground_valid and gap()
    if not g then return 'bearing', 0 end
    if g.dist > params.front_reach_m then
      local d = wrap(g.lo + g.width / 2)
      if g.x and params.carry_max_s > 0 and math.abs(d) < params.orbit_up_to_deg then return 'carry', d end
      return 'far', d
    end
    if g.x and g.ball_width < params.dribble_below_deg then
      local tx = params.goal_x - params.dribble_to_m
      return 'dribble', wrap(math.deg(math.atan(-g.y, tx - g.x)) - g.theta)
    end
    local m = math.min(g.width / 2, params.aim_margin_deg)
    if inside(g, 0, m) then return 'shoot', 0 end
    if g.dist < params.diagonal_reach_m then
      for _, d in ipairs({45, -45}) do
        if inside(g, d, 15) then return 'shoot', d end
      end
    end
    return 'orbit', wrap(g.lo + math.max(m, math.min(g.width - m, wrap(0 - g.lo))))
  end
  function plan_mode() return (decide()) end
  -- The net's bearing when the robot does not know where it stands.
  function net_bearing()
    if SearchNet.net_found then return SearchNet.net_pan_deg end
    -- Net not found: kick away from our own goal if it was seen, else sideways, and look again
    -- from the new position.
    if SearchNet.own_goal_seen then return SearchNet.own_goal_pan_deg > 0 and -90 or 90 end
    return 90
  end
  function kick()
    local mode, d = decide()
    return kick_towards(mode == 'bearing' and net_bearing() or d)
  end
  -- Where to walk round the ball to (max_orbits times between two approaches): by the plan, or
  -- by the net's bearing when it is off to the side but not behind.
  function orbit_deg()
    local mode, d = decide()
    if mode == 'bearing' then return SearchNet.net_pan_deg end
    return d
  end
  function should_orbit()
    if orbits >= params.max_orbits then return false end
    local mode, d = decide()
    if mode == 'bearing' then
      d = SearchNet.net_pan_deg
      if not SearchNet.net_found then return false end
    end
    if mode == 'shoot' then return false end
    local a = math.abs(d)
    if mode == 'dribble' or mode == 'carry' then return a > params.front_kick_deg end
    -- A short walk round does not turn the robot at all (the walk's ramps take longer than it):
    -- it would only scan again. The kick from here is still inside the aimed part of the gap.
    if mode == 'orbit' and a < params.min_orbit_deg then return false end
    -- Further round than orbit_up_to_deg: kick to that side instead (0: the paper's Player).
    if a >= params.orbit_up_to_deg then return false end
    return mode == 'orbit' or a > params.front_kick_deg
  end
  function should_dribble()
    local mode = plan_mode()
    return mode == 'dribble' or mode == 'carry'
  end
  -- After a walk round by the plan (the net's sides or the pose), the robot faces the plan's
  -- direction: the plan is walked or kicked ahead without another scan (2 to 4 s). By the net's
  -- bearing alone, which a partial view of the net gives, or with the goal near, where the
  -- robot's view of the posts is not the ball's, it looks again.
  function orbit_done() return state_time > math.rad(math.abs(orbit_pan)) / 0.2 end
  function needs_recheck()
    local g = Perception.ball_ground_valid and gap()
    return not g or plan_mode() == 'bearing' or g.dist < params.recheck_within_m
  end
  function front_kick() return Perception.ball_ground_y >= 0 and 'kick_front_left' or 'kick_front_right' end
  -- Long enough to walk the ball most of the way to the point in front of the goal; carried,
  -- until it is carry_past_m inside a kick's reach.
  function dribble_time()
    local g = gap()
    if plan_mode() == 'carry' then
      return math.min(params.carry_max_s, (g.dist - params.front_reach_m + params.carry_past_m) / 0.1)
    end
    local tx = params.goal_x - params.dribble_to_m
    return math.min(12, math.sqrt((tx - g.x) ^ 2 + g.y ^ 2) / 0.1)
  end
  -- Sideways while carrying: towards the ball's side, full speed 5 cm off the middle; forward
  -- slower the more it is off (at 8 cm, none) and not at all once it is beside the feet, so that
  -- the robot does not walk past it.
  function carry_side()
    if not Perception.ball_ground_valid then return 0 end
    return math.max(-1, math.min(1, Perception.ball_ground_y / 0.05))
  end
  function carry_speed()
    if not Perception.ball_ground_valid then return 0.5 end
    if Perception.ball_ground_x < 0.1 then return 0 end
    return 1 - math.min(1, math.max(0, math.abs(Perception.ball_ground_y) - 0.03) / 0.05)
  end
  function ball_placed() return Perception.ball_visible and Perception.ball_ground_valid end
  function align(axis)
    if not Perception.ball_ground_valid then return 0 end
    local s = spot[chosen]
    local v = axis == 1 and Perception.ball_ground_x - s[1] or Perception.ball_ground_y - s[2]
    return math.max(-0.5, math.min(0.5, v))
  end
outputs:
  # Where the ball was last seen (left positive): the search turns that way first.
  last_ball_bearing_deg: "last_bearing"
  orbits: "orbits"
  kick: {type: enum, values: [kick_front_left, kick_front_right, kick_diagonal_left, kick_diagonal_right, kick_lateral_left, kick_lateral_right], value: "chosen"}
initial: LookForBall
any:
  - {to: Fallen, when: "Inertial.fallen", for: 0.3}
states:
  LookForBall:
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      # Sweeps of 2.6 s rather than 3 (77 deg/s): the search at the start is mostly the first two.
      # Lost near (the top camera loses a ball close ahead): the first sweep starts just right of
      # where it was, so it is seen again within a few tenths of a second, not after half a
      # sweep; lost at the feet, the turn looks with the bottom camera first.
      SearchBall: {turn: "last_bearing >= 0 and 1 or -1", first: "last_distance > 1 and 'far' or 'near'", sweep_s: 2.6,
                   from_deg: "last_distance > 0 and last_distance < 2 and math.max(-100, math.min(100, last_bearing - 20)) or -100",
                   turn_first: "last_distance > 0 and last_distance < 0.5 and 'bottom' or 'top'"}
      Team: {chasing: false}
    transitions:
      - {to: Support, when: "Team.mate_has_ball", for: 0.5}
      - {to: Approach, when: "Perception.ball_visible", for: 0.1}
      # (not last_distance: it chose SearchBall's order for this search)
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  Approach:
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FollowBall: {}
      Team: {chasing: true}
    on_enter: [{set: orbits, to: 0}]
    transitions:
      - {to: Support, when: "Team.mate_has_ball", for: 0.5}
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: SeekNet, when: "ball_placed() and Perception.ball_distance < params.kick_distance_m"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  SeekNet:
    activate:
      Inertial: {}
      # The horizon in 3 s rather than 4 (73 deg/s, 2.4 deg a frame: the posts are still taken
      # whole and centred): the robot stands still for it once or twice a goal.
      SearchNet: {goal: "params.goal", sweep_s: 3}
      Team: {chasing: true}
    transitions:
      - {to: Orbit, when: "SearchNet.complete and Perception.ball_visible and should_orbit()",
         do: [{set: orbit_pan, to: "orbit_deg()"}, {set: plan, to: "plan_mode()"}, {set: dribble_s, to: "should_dribble() and dribble_time() or 0"}, {set: recheck, to: "needs_recheck()"}]}
      - {to: Carry, when: "SearchNet.complete and Perception.ball_visible and plan_mode() == 'carry'",
         do: [{set: dribble_s, to: "dribble_time()"}, {set: plan, to: "plan_mode()"}]}
      - {to: Dribble, when: "SearchNet.complete and Perception.ball_visible and should_dribble()",
         do: [{set: dribble_s, to: "dribble_time()"}, {set: plan, to: "plan_mode()"}]}
      - {to: Kick, when: "SearchNet.complete and Perception.ball_visible",
         do: [{set: chosen, to: "kick()"}, {set: plan, to: "plan_mode()"}]}
      - {to: LookForBall, when: "SearchNet.complete and state_time > 1.5 and not Perception.ball_visible"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  Orbit:
    # Round the ball by the net's bearing (the turn rate is max_sideways / radius), then look again.
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FaceBall: {}
      Orbit: {direction: "orbit_pan > 0 and 1 or -1", radius_m: 0.25}
      Team: {chasing: true}
    on_enter: [{set: orbits, to: "orbits + 1"}]
    transitions:
      - {to: Approach, when: "Perception.ball_age > params.lost_after_s or (Perception.ball_ground_valid and Perception.ball_distance > 0.5)"}
      - {to: Carry, when: "orbit_done() and not recheck and plan == 'carry'"}
      - {to: Dribble, when: "orbit_done() and not recheck and plan == 'dribble'"}
      - {to: Kick, when: "orbit_done() and not recheck and Perception.ball_visible", do: [{set: chosen, to: "front_kick()"}]}
      - {to: SeekNet, when: "orbit_done()"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  Dribble:
    # Walk through the ball: the feet push it on, towards the front of the goal; then look again.
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FollowBall: {}
      Team: {chasing: true}
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: Approach, when: "state_time > dribble_s"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  Carry:
    # Walk the ball on towards the goal, facing where the plan said: straight on, stepping
    # sideways to keep it in front of the feet, never turning after it (FollowBall turns to
    # wherever a push sent the ball, and the ball leaves the way it turned). Then look again.
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FaceBall: {}
      GoStraight: {speed: "carry_speed()", sideways: "carry_side()"}
      Team: {chasing: true}
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: Approach, when: "state_time > dribble_s or (ball_placed() and math.abs(Perception.ball_ground_y) > 0.25)"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  Kick:
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FaceBall: {}
      # The walk to the kick's spot at the walk's full speed (FixMove's default is half): up to
      # 7 cm sideways for a front kick takes 1.4 s rather than 2.8.
      FixMove: {movement: "chosen", align_x: "align(1)", align_y: "align(2)", align_speed: 1}
      Team: {chasing: true}
    transitions:
      - {to: Approach, when: "FixMove.done and Perception.ball_visible"}
      - {to: LookForBall, when: "FixMove.done or FixMove.phase == 'failed'", do: [{set: last_distance, to: 9}]}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}, {set: last_distance, to: "Perception.ball_distance"}]}
  Support:
    # A teammate goes for the ball and would be there sooner: stand, keep the ball in view, and
    # go for it again once the teammate no longer claims it or we would be sooner.
    activate:
      Inertial: {}
      WatchBall: {}
      Team: {chasing: false}
    transitions:
      - {to: Approach, when: "not Team.mate_has_ball and Perception.ball_visible", for: 1.0}
      - {to: LookForBall, when: "not Team.mate_has_ball", for: 3.0}
  Fallen:
    activate:
      Inertial: {}
      Team: {chasing: false}  # teammates hear that we fell, and stop leaving the ball to us
      FixMove: {movement: "Inertial.fallen_front and 'getup_front' or 'getup_back'", $restart: true}
    transitions:
      - {to: LookForBall, when: "FixMove.done and not Inertial.fallen"}
      - {to: Fallen, when: "FixMove.phase == 'failed' or (FixMove.done and Inertial.fallen)"}
