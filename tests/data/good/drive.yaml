# yaml-language-server: $schema=../../../schemas/behavior.schema.json
# Every construct of the format, against the checker's test components.
component: CheckDrive
rate_hz: 50
doc: Drives while the sensor sees something.
params:
  gain: {type: number, default: 0.5, min: 0, max: 1, doc: speed per unit of x}
  eager: {type: bool, default: false}
  style: {type: enum, values: [calm, wild], default: calm}
outputs:
  level: "CheckSensor.x * 2"
  moving: {type: bool, value: "state == 'Go'"}
  phase: {type: enum, values: [waiting, going], value: "state == 'Go' and 'going' or 'waiting'", doc: where it is}
lua: |
  function clamp(v)
    return math.max(-1, math.min(1, v))
  end
initial: Wait
any:
  - {to: Wait, when: "not CheckSensor.seen and state ~= 'Wait'", for: 0.2}
states:
  Wait:
    doc: nothing seen yet
    activate:
      CheckSensor: {$rate_hz: 100, $role: provider}
    transitions:
      - to: Go
        when: CheckSensor.seen and CheckSensor.x > 0.5
        for: 0.1
  Go:
    activate:
      CheckSensor: {}
      CheckMotor:
        speed: clamp(CheckSensor.x * params.gain)
        on: true
        mode: fast
    transitions:
      - {to: Wait, when: "CheckSensor.x <= 0.5"}
