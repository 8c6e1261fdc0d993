# yaml-language-server: $schema=../../schemas/behavior.schema.json
# ObstacleStop: walk straight ahead and stop when the chest sonars report an obstacle in front
# (the paper's ObstacleDetector, section 4: examples/obstacle/obstacle_detector.cpp); walk on
# once the way has been clear for a second.
component: ObstacleStop
rate_hz: 10
params:
  distance_mm: {type: number, default: 500, min: 0, max: 2550, doc: "stop when something in front is nearer than this"}
outputs:
  stopped: {type: bool, value: "state == 'Stopped'"}
initial: Walking
states:
  Walking:
    activate:
      ObstacleDetector: {distance_mm: "params.distance_mm", $role: provider}
      Body: {v: 1, w: 0}
    transitions:
      - {to: Stopped, when: "ObstacleDetector.obstacle == 'front'"}
  Stopped:
    activate:
      ObstacleDetector: {distance_mm: "params.distance_mm", $role: provider}
      Body: {v: 0, w: 0}
    transitions:
      - {to: Walking, when: "ObstacleDetector.obstacle == 'none'", for: 1.0}
