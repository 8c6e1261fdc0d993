# yaml-language-server: $schema=../schemas/behavior.schema.json
# SearchNet (paper 5.6): with the robot stopped, remember where the head looks (at the ball),
# switch perception to the goals and sweep the horizon; then look for the ball again and bring
# the head back. Outputs whether it is complete and where the net is.
component: SearchNet
rate_hz: 10
params:
  goal: {type: enum, values: [blue, yellow], default: blue, doc: "the net to find"}
  sweep_s: {type: number, default: 4, min: 1, max: 20}
lua: |
  saved_pan, saved_tilt = 0, 20
  centred, in_view = false, false
  found, net_pan, own_seen, own_pan = false, 0, false, 0
  local half_fov_tan = math.tan(math.rad(47.8 / 2))
  -- Bearing of a goal seen at normalised image x: head pan plus the angle within the image.
  local function bearing(x) return Head.pan_deg - math.deg(math.atan(x * half_fov_tan)) end
  -- Called every step from an output: remembers the head at the start of the scan, and the
  -- bearings of the net and of our own goal while scanning.
  function observe()
    if state == 'Scanning' then
      if state_time == 0 then
        saved_pan, saved_tilt = Head.pan_deg, Head.tilt_deg
        found, own_seen, centred, in_view = false, false, false, false
      end
      -- (not "c and a or b": that gives b whenever a is false)
      local net_vis, net_x, own_vis, own_x
      if params.goal == 'blue' then
        net_vis, net_x = Perception.blue_goal_visible, Perception.blue_goal_x
        own_vis, own_x = Perception.yellow_goal_visible, Perception.yellow_goal_x
      else
        net_vis, net_x = Perception.yellow_goal_visible, Perception.yellow_goal_x
        own_vis, own_x = Perception.blue_goal_visible, Perception.blue_goal_x
      end
      in_view = net_vis
      if net_vis then
        -- A goal at the image border is seen in part: its bearing is best taken centred.
        if not centred then net_pan = bearing(net_x) end
        found = true
        centred = centred or math.abs(net_x) < 0.25
      end
      if own_vis then
        own_seen = true
        own_pan = bearing(own_x)
      end
    end
    return found
  end
  function scan_pan(t, period)
    return math.max(-110, math.min(110, -110 + 220 * t / period))
  end
outputs:
  net_found: {type: bool, value: "observe()"}
  net_pan_deg: "net_pan"
  own_goal_seen: {type: bool, value: "own_seen"}
  own_goal_pan_deg: "own_pan"
  complete: {type: bool, value: "state == 'Done'"}
initial: Scanning
states:
  Scanning:
    activate:
      Perception: {stimulus: goals, camera: top}
      Head: {mode: position, pan_deg: "scan_pan(state_time, params.sweep_s)", tilt_deg: -5}
    transitions:
      - {to: Recovering, when: "found and (centred or not in_view) and state_time > 0.3"}
      - {to: Recovering, when: "state_time >= params.sweep_s + 0.3"}
  Recovering:
    activate:
      Perception: {stimulus: ball, camera: bottom}
      Head: {mode: position, pan_deg: "saved_pan", tilt_deg: "saved_tilt"}
    transitions:
      - {to: Done, when: "Head.at_target or state_time > 2"}
  Done:
    activate:
      Perception: {stimulus: ball, camera: bottom}
      Head: {mode: position, pan_deg: "saved_pan", tilt_deg: "saved_tilt"}
