# yaml-language-server: $schema=../schemas/behavior.schema.json
# Player (paper 5.7): the forward. Find the ball, walk to it, look for the net, kick towards it;
# get up when fallen.
component: Player
rate_hz: 10
params:
  goal: {type: enum, values: [blue, yellow], default: blue, doc: "the net to score in"}
  kick_distance_m: {type: number, default: 0.3, min: 0.1, max: 1, doc: "ball distance at which to stop and seek the net"}
  front_kick_deg: {type: number, default: 15, min: 0, max: 90, doc: "net within this bearing: front kick"}
  orbit_up_to_deg: {type: number, default: 110, min: 0, max: 180, doc: "net further off than front_kick_deg but within this: walk round the ball to face it"}
  lost_after_s: {type: number, default: 1.0, min: 0.1, max: 10}
vars:
  chosen: {type: enum, values: [kick_front_left, kick_front_right, kick_diagonal_left, kick_diagonal_right, kick_lateral_left, kick_lateral_right], default: kick_front_right, doc: "the kick chosen on leaving SeekNet"}
  last_bearing: {type: number, default: 1, doc: "deg: where the ball was last seen on the ground, left positive"}
  orbit_pan: {type: number, default: 0, doc: "deg: the net's bearing when the orbit began"}
  orbits: {type: number, default: 0, doc: "orbits since the last approach"}
lua: |
  -- Where the ball must lie for each kick (robot frame, m; motions/README.md), to align to.
  local spot = {
    kick_front_left = {0.17, 0.07}, kick_front_right = {0.17, -0.07},
    kick_diagonal_left = {0.13, 0.13}, kick_diagonal_right = {0.13, -0.13},
    kick_lateral_left = {0.12, 0.10}, kick_lateral_right = {0.12, -0.10},
  }
  -- Kick choice from where the net is (paper Fig. 31): ahead -> front, at an angle -> diagonal,
  -- to the side -> lateral, with the leg on the net's side. Net not found: kick away from our
  -- own goal if it was seen, else sideways, and look again from the new position.
  function kick()
    local pan
    if SearchNet.net_found then
      pan = SearchNet.net_pan_deg
    elseif SearchNet.own_goal_seen then
      pan = SearchNet.own_goal_pan_deg > 0 and -90 or 90
    else
      pan = 90
    end
    local a = math.abs(pan)
    if a < params.front_kick_deg + 10 then
      return Perception.ball_ground_y >= 0 and 'kick_front_left' or 'kick_front_right'
    end
    local side = pan > 0 and 'left' or 'right'
    if a < 65 then return 'kick_diagonal_' .. side end
    return 'kick_lateral_' .. side
  end
  -- The net off to the side but not behind: walk round the ball towards it (twice at most
  -- between two approaches).
  function should_orbit()
    local a = math.abs(SearchNet.net_pan_deg)
    return SearchNet.net_found and a > params.front_kick_deg and a < params.orbit_up_to_deg and orbits < 2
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
      SearchBall: {turn: "last_bearing >= 0 and 1 or -1"}
    transitions:
      - {to: Approach, when: "Perception.ball_visible", for: 0.1}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  Approach:
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FollowBall: {}
    on_enter: [{set: orbits, to: 0}]
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: SeekNet, when: "ball_placed() and Perception.ball_distance < params.kick_distance_m"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  SeekNet:
    activate:
      Inertial: {}
      SearchNet: {goal: "params.goal"}
    transitions:
      - {to: Orbit, when: "SearchNet.complete and Perception.ball_visible and should_orbit()",
         do: [{set: orbit_pan, to: "SearchNet.net_pan_deg"}]}
      - {to: Kick, when: "SearchNet.complete and Perception.ball_visible", do: [{set: chosen, to: "kick()"}]}
      - {to: LookForBall, when: "SearchNet.complete and state_time > 1.5 and not Perception.ball_visible"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  Orbit:
    # Round the ball by the net's bearing (the turn rate is max_sideways / radius), then look again.
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FaceBall: {}
      Orbit: {direction: "orbit_pan > 0 and 1 or -1", radius_m: 0.25}
    on_enter: [{set: orbits, to: "orbits + 1"}]
    transitions:
      - {to: Approach, when: "Perception.ball_age > params.lost_after_s or (Perception.ball_ground_valid and Perception.ball_distance > 0.5)"}
      - {to: SeekNet, when: "state_time > math.rad(math.abs(orbit_pan)) / 0.2"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  Kick:
    activate:
      Inertial: {}
      Perception: {stimulus: ball}
      FaceBall: {}
      FixMove: {movement: "chosen", align_x: "align(1)", align_y: "align(2)"}
    transitions:
      - {to: Approach, when: "FixMove.done and Perception.ball_visible"}
      - {to: LookForBall, when: "FixMove.done or FixMove.phase == 'failed'"}
      - {when: "ball_placed()", do: [{set: last_bearing, to: "Perception.ball_bearing_deg"}]}
  Fallen:
    activate:
      Inertial: {}
      FixMove: {movement: "Inertial.fallen_front and 'getup_front' or 'getup_back'", $restart: true}
    transitions:
      - {to: LookForBall, when: "FixMove.done and not Inertial.fallen"}
      - {to: Fallen, when: "FixMove.phase == 'failed' or (FixMove.done and Inertial.fallen)"}
