# yaml-language-server: $schema=../schemas/behavior.schema.json
# SearchBall (paper 5.5): scan with the head, bottom camera first, then the top one (the top one
# first when the ball is likely far: after a kick); after three sweeps (two when
# far: the one at the feet is left to the turn), turn while scanning. It does not look at
# perception: its parent stops it.
component: SearchBall
rate_hz: 10
params:
  sweep_s: {type: number, default: 3, min: 0.5, max: 20, doc: "seconds for one head sweep (one camera)"}
  turn: {type: number, default: 1, min: -1, max: 1, doc: "turn speed in BodySearch, left positive"}
  first: {type: enum, values: [near, far], default: near, doc: "far: the top camera's sweep first"}
  turn_camera_s: {type: number, default: 13, min: 1, max: 60, doc: "BodySearch: seconds per camera, about one turn, so each camera sees all around"}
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
  function turn_camera(t, period) return math.floor(t / period) % 2 == 0 and 'top' or 'bottom' end
  function turn_tilt(t, period) return turn_camera(t, period) == 'top' and 12 or 0 end
outputs:
  sweeps: "math.floor(state_time / params.sweep_s)"
initial: HeadSearch
states:
  HeadSearch:
    activate:
      Perception: {camera: "camera_at(state_time, params.sweep_s)"}
      Head: {mode: position, pan_deg: "sweep_pan(state_time, params.sweep_s)", tilt_deg: "tilt_at(state_time, params.sweep_s)"}
    transitions:
      - {to: BodySearch, when: "state_time >= (params.first == 'far' and 2 or 3) * params.sweep_s"}
  BodySearch:
    activate:
      Perception: {camera: "turn_camera(state_time, params.turn_camera_s)"}
      Head: {mode: position, pan_deg: "sweep_pan(state_time, params.sweep_s) * 0.5", tilt_deg: "turn_tilt(state_time, params.turn_camera_s)"}
      Body: {v: 0, w: "params.turn"}
