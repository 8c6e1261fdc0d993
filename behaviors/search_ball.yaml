# yaml-language-server: $schema=../schemas/behavior.schema.json
# SearchBall (paper 5.5): scan with the head, bottom camera first, switching cameras each sweep;
# after two sweeps, turn while scanning. It does not look at perception: its parent stops it.
component: SearchBall
rate_hz: 10
params:
  sweep_s: {type: number, default: 3, min: 0.5, max: 20, doc: "seconds for one head sweep (one camera)"}
  turn: {type: number, default: 1, min: -1, max: 1, doc: "turn speed in BodySearch, left positive"}
  turn_camera_s: {type: number, default: 13, min: 1, max: 60, doc: "BodySearch: seconds per camera, about one turn, so each camera sees all around"}
lua: |
  -- Head pan for a triangle sweep: right to left on even sweeps, back on odd ones.
  function sweep_pan(t, period)
    local k = (t % (2 * period)) / period
    local p = k < 1 and k or 2 - k
    return -100 + 200 * p
  end
  -- Bottom camera on the first sweep, then alternate.
  function camera_at(t, period)
    return math.floor(t / period) % 2 == 0 and 'bottom' or 'top'
  end
  -- The bottom camera at tilt 0 sees the ground from 0.3 to 1.2 m, the top one at 12 deg from
  -- 0.8 m to the horizon: together, no gap.
  function tilt_at(t, period)
    return camera_at(t, period) == 'bottom' and 0 or 12
  end
outputs:
  sweeps: "math.floor(state_time / params.sweep_s)"
initial: HeadSearch
states:
  HeadSearch:
    activate:
      Perception: {camera: "camera_at(state_time, params.sweep_s)"}
      Head: {mode: position, pan_deg: "sweep_pan(state_time, params.sweep_s)", tilt_deg: "tilt_at(state_time, params.sweep_s)"}
    transitions:
      - {to: BodySearch, when: "state_time >= 2 * params.sweep_s"}
  BodySearch:
    activate:
      # Far first: the top camera for a whole turn, then the bottom one. Switching each sweep
      # while turning would look at the same directions with the same camera every turn.
      Perception: {camera: "camera_at(state_time + params.turn_camera_s, params.turn_camera_s)"}
      Head: {mode: position, pan_deg: "sweep_pan(state_time, params.sweep_s) * 0.5", tilt_deg: "tilt_at(state_time + params.turn_camera_s, params.turn_camera_s)"}
      Body: {v: 0, w: "params.turn"}
