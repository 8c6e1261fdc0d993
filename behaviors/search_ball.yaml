# yaml-language-server: $schema=../schemas/behavior.schema.json
# SearchBall (paper 5.5): scan with the head, bottom camera first, then the top one (the top one
# first when the ball is likely far: after a kick); after three sweeps (two when
# far: the one at the feet is left to the turn), turn while scanning. It does not look at
# perception: its parent stops it. A parent that knows where the ball was starts the first sweep
# there (from_deg). While turning, the head looks the way the body turns, so what the sweeps did
# not see comes into view at once rather than after half a turn.
component: SearchBall
rate_hz: 10
params:
  sweep_s: {type: number, default: 3, min: 0.5, max: 20, doc: "seconds for one head sweep (one camera)"}
  turn: {type: number, default: 1, min: -1, max: 1, doc: "turn speed in BodySearch, left positive"}
  first: {type: enum, values: [near, far], default: near, doc: "far: the top camera's sweep first"}
  turn_camera_s: {type: number, default: 13, min: 1, max: 60, doc: "BodySearch: seconds per camera, about one turn, so each camera sees all around"}
  from_deg: {type: number, default: -100, min: -100, max: 100, doc: "head pan where the first sweep starts (it goes left first)"}
  turn_first: {type: enum, values: [top, bottom], default: top, doc: "BodySearch: the camera of the first turn (bottom: the ball was lost at the feet)"}
  turn_pan_deg: {type: number, default: 90, min: 0, max: 110, doc: "BodySearch: the head this far towards the turn"}
lua: |
  -- Head pan for a triangle sweep: right to left on even sweeps, back on odd ones.
  function sweep_pan(t, period)
    local k = (t % (2 * period)) / period
    local p = k < 1 and k or 2 - k
    return -100 + 200 * p
  end
  -- Three sweeps: the bottom camera at tilt 0 (0.3 to 1.2 m), the top camera at 12 deg (0.8 m to
  -- the horizon), then the bottom camera looking down at the feet (to 0.4 m): no gap.
  local phases = {near = {{'bottom', 0}, {'top', 12}, {'bottom', 25}}, far = {{'top', 12}, {'bottom', 0}, {'bottom', 25}}}
  function phase_at(t, period) return phases[params.first][math.floor(t / period) % 3 + 1] end
  function camera_at(t, period) return phase_at(t, period)[1] end
  function tilt_at(t, period) return phase_at(t, period)[2] end
  -- While turning: a whole turn with the top camera, then one with the bottom camera; switching
  -- every sweep would look the same way with the same camera on every turn.
  function turn_camera(t, period)
    local other = params.turn_first == 'top' and 'bottom' or 'top'
    return math.floor(t / period) % 2 == 0 and params.turn_first or other
  end
  function turn_tilt(t, period) return turn_camera(t, period) == 'top' and 12 or 0 end
  -- The first sweep from from_deg: the triangle shifted in time to pass there at the start.
  function head_pan(t, period) return sweep_pan(t + period * (params.from_deg + 100) / 200, period) end
  -- Turning, the head looks ahead of the turn; standing (turn 0), it sweeps half as wide.
  function turn_pan(t, period)
    if params.turn > 0 then return params.turn_pan_deg end
    if params.turn < 0 then return -params.turn_pan_deg end
    return sweep_pan(t, period) * 0.5
  end
outputs:
  sweeps: "math.floor(state_time / params.sweep_s)"
initial: HeadSearch
states:
  HeadSearch:
    activate:
      Perception: {camera: "camera_at(state_time, params.sweep_s)"}
      Head: {mode: position, pan_deg: "head_pan(state_time, params.sweep_s)", tilt_deg: "tilt_at(state_time, params.sweep_s)"}
    transitions:
      - {to: BodySearch, when: "state_time >= (params.first == 'far' and 2 or 3) * params.sweep_s"}
  BodySearch:
    activate:
      Perception: {camera: "turn_camera(state_time, params.turn_camera_s)"}
      Head: {mode: position, pan_deg: "turn_pan(state_time, params.sweep_s)", tilt_deg: "turn_tilt(state_time, params.turn_camera_s)"}
      Body: {v: 0, w: "params.turn"}
