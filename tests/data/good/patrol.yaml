# yaml-language-server: $schema=../../../schemas/behavior.schema.json
# A state machine that activates another one (drive.yaml) and modulates its params.
component: CheckPatrol
initial: Drive
states:
  Drive:
    activate:
      CheckDrive: {gain: 0.8, eager: true, style: wild}
    transitions:
      - to: Rest
        when: CheckDrive.level > 1.5 and CheckDrive.state == 'Go'
  Rest:
    activate:
      CheckMotor: {on: false}
    transitions:
      - to: Drive
        when: state_time > 2
