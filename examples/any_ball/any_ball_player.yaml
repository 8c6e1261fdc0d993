# yaml-language-server: $schema=../../schemas/behavior.schema.json
# AnyBallPlayer (paper 7.4, the Any Ball Challenge): find a ball of any colour and walk up to it.
# The forward's FaceBall and FollowBall in one machine, with Perception in its "any_ball" mode
# (round blobs of any colour but green under the horizon) instead of the calibrated orange.
# The search is the forward's SearchBall: it moves the head and the cameras, never the stimulus.
component: AnyBallPlayer
rate_hz: 10
params:
  turn_threshold_deg: {type: number, default: 35, min: 0, max: 90, doc: "|head pan| beyond which the robot turns"}
  straight_threshold_deg: {type: number, default: 12, min: 0, max: 90}
  stop_distance_m: {type: number, default: 0.3, min: 0.1, max: 1, doc: "stop this close to the ball"}
  lost_after_s: {type: number, default: 1.0, min: 0.1, max: 10}
outputs:
  at_ball: {type: bool, value: "state == 'AtBall'"}
initial: LookForBall
states:
  LookForBall:
    activate:
      Perception: {stimulus: any_ball}
      SearchBall: {}
    transitions:
      - {to: Approach, when: "Perception.ball_visible", for: 0.1}
  Approach:
    activate:
      Perception: {stimulus: any_ball, $role: provider}
      Head:
        mode: velocity
        pan: "Perception.ball_visible and Perception.ball_x or 0"
        tilt: "Perception.ball_visible and Perception.ball_y or 0"
      Body: {v: 1, w: 0}
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: AtBall, when: "Perception.ball_visible and Perception.ball_ground_valid and Perception.ball_distance < params.stop_distance_m"}
      - {to: Turn, when: "math.abs(Head.pan_deg) > params.turn_threshold_deg"}
  Turn:
    activate:
      Perception: {stimulus: any_ball, $role: provider}
      Head:
        mode: velocity
        pan: "Perception.ball_visible and Perception.ball_x or 0"
        tilt: "Perception.ball_visible and Perception.ball_y or 0"
      Body: {v: 0, w: "Head.pan_deg > 0 and 1 or -1"}
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: Approach, when: "math.abs(Head.pan_deg) <= params.straight_threshold_deg"}
  AtBall:
    activate:
      Perception: {stimulus: any_ball, $role: provider}
      Head:
        mode: velocity
        pan: "Perception.ball_visible and Perception.ball_x or 0"
        tilt: "Perception.ball_visible and Perception.ball_y or 0"
      Body: {v: 0, w: 0}
    transitions:
      - {to: LookForBall, when: "Perception.ball_age > params.lost_after_s"}
      - {to: Approach, when: "Perception.ball_visible and Perception.ball_distance > params.stop_distance_m + 0.2", for: 1.0}
