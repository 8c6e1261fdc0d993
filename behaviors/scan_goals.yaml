# yaml-language-server: $schema=../schemas/behavior.schema.json
# ScanGoals: sweep the head along the horizon with the top camera so that goals come into view:
# each goal seen with both posts gives Perception a pose (WalkToPose and GameState use it).
# `everything` also looks for the ball on the way (re-entering the field after a penalty).
component: ScanGoals
rate_hz: 30
params:
  look_for: {type: enum, values: [goals, everything], default: goals}
  sweep_s: {type: number, default: 4, min: 1, max: 20, doc: "seconds from one side to the other"}
  pan_deg: {type: number, default: 100, min: 0, max: 119, doc: "the sweep goes from -pan_deg to +pan_deg"}
  tilt_deg: {type: number, default: -5, min: -38, max: 29}
lua: |
  -- A triangle from -pan to +pan and back, starting ahead.
  function pan(t)
    local k = (t / params.sweep_s + 0.5) % 2
    local p = k < 1 and k or 2 - k
    return params.pan_deg * (2 * p - 1)
  end
initial: Scan
states:
  Scan:
    activate:
      Perception: {stimulus: "params.look_for", camera: top}
      Head: {mode: position, pan_deg: "pan(state_time)", tilt_deg: "params.tilt_deg"}
