# yaml-language-server: $schema=../schemas/behavior.schema.json
# SearchNet (paper 5.6): with the robot stopped, remember where the head looks (at the ball),
# switch perception to the goals and sweep the horizon; then look for the ball again and bring
# the head back. Outputs whether it is complete and where the net is.
component: SearchNet
rate_hz: 10
params:
  goal: {type: enum, values: [blue, yellow], default: blue, doc: "the net to find"}
  sweep_s: {type: number, default: 4, min: 1, max: 20}
  close_gap_deg: {type: number, default: 25, min: 0, max: 180, doc: "the net never whole in the image (close): its outermost sides are its own once this far apart (a post alone is a few degrees wide)"}
vars:
  saved_pan: {type: number, default: 0, doc: "deg: where the head looked (at the ball) when the scan began"}
  saved_tilt: {type: number, default: 20, doc: "deg: likewise"}
  found: {type: bool, default: false, doc: "the net was seen in this scan"}
  centred: {type: bool, default: false, doc: "the net was seen near the image centre (its bearing is best then)"}
  in_view: {type: bool, default: false, doc: "the net is in the image now"}
  net_pan: {type: number, default: 0, doc: "deg: the net's bearing, left positive"}
  own_seen: {type: bool, default: false, doc: "our own goal was seen in this scan"}
  own_pan: {type: number, default: 0, doc: "deg: our own goal's bearing"}
  whole_seen: {type: bool, default: false, doc: "the net was seen with both posts in one image in this scan"}
  left_seen: {type: bool, default: false, doc: "the net's left side was inside the image in this scan"}
  left_pan: {type: number, default: 0, doc: "deg: the leftmost bearing of it (a post seen alone has two sides)"}
  right_seen: {type: bool, default: false}
  right_pan: {type: number, default: 0, doc: "deg: the rightmost"}
  fixes: {type: number, default: 0, doc: "goal-based poses taken in this scan"}
  pose_x: {type: number, default: 0, doc: "m, field frame: their mean"}
  pose_y: {type: number, default: 0}
  pose_theta: {type: number, default: 0, doc: "deg: their mean, wrapped"}
lua: |
  -- The net and our own goal as Perception sees them now, by the goal we play for.
  -- (not "c and a or b" for booleans: that gives b whenever a is false)
  function net_visible()
    if params.goal == 'blue' then return Perception.blue_goal_visible end
    return Perception.yellow_goal_visible
  end
  function net_x() return params.goal == 'blue' and Perception.blue_goal_x or Perception.yellow_goal_x end
  -- Bearings of the net (robot frame, deg), which Perception takes through its frame's camera pose.
  function net_bearing(which)
    if params.goal == 'blue' then
      if which == 'left' then return Perception.blue_goal_left_deg end
      if which == 'right' then return Perception.blue_goal_right_deg end
      return Perception.blue_goal_bearing_deg
    end
    if which == 'left' then return Perception.yellow_goal_left_deg end
    if which == 'right' then return Perception.yellow_goal_right_deg end
    return Perception.yellow_goal_bearing_deg
  end
  function net_side_in(which)
    if params.goal == 'blue' then
      return Perception.blue_goal_visible and (which == 'left' and Perception.blue_goal_left_in or which == 'right' and Perception.blue_goal_right_in)
    end
    return Perception.yellow_goal_visible and (which == 'left' and Perception.yellow_goal_left_in or which == 'right' and Perception.yellow_goal_right_in)
  end
  function net_whole()
    if params.goal == 'blue' then return Perception.blue_goal_visible and Perception.blue_goal_posts end
    return Perception.yellow_goal_visible and Perception.yellow_goal_posts
  end
  -- The outermost sides seen are the net's once both posts were in one image, or, close, once
  -- they are wider apart than a post alone.
  function gap_seen()
    return left_seen and right_seen and left_pan > right_pan and (whole_seen or left_pan - right_pan >= params.close_gap_deg)
  end
  function own_bearing() return params.goal == 'blue' and Perception.yellow_goal_bearing_deg or Perception.blue_goal_bearing_deg end
  function own_visible()
    if params.goal == 'blue' then return Perception.yellow_goal_visible end
    return Perception.blue_goal_visible
  end
  -- The running mean of the fixes; the heading's by its wrapped difference (poses near +-180).
  function mean(old, new) return old + (new - old) / (fixes + 1) end
  function mean_deg(old, new) return old + ((new - old + 180) % 360 - 180) / (fixes + 1) end
  function scan_pan(t, period)
    return math.max(-110, math.min(110, -110 + 220 * t / period))
  end
outputs:
  net_found: {type: bool, value: "found"}
  net_pan_deg: "net_pan"
  own_goal_seen: {type: bool, value: "own_seen"}
  own_goal_pan_deg: "own_pan"
  gap_valid: {type: bool, value: "gap_seen()", doc: "both sides of the net were seen in this scan"}
  gap_left_deg: {value: "left_pan", doc: "the net's left side's bearing (its post's outer edge)"}
  gap_right_deg: "right_pan"
  complete: {type: bool, value: "state == 'Done'"}
  pose_valid: {type: bool, value: "fixes > 0", doc: "a goal gave the robot's pose in this scan"}
  pose_x: "pose_x"
  pose_y: "pose_y"
  pose_theta_deg: "pose_theta"
initial: Scanning
states:
  Scanning:
    activate:
      Perception: {stimulus: goals, camera: top}
      Head: {mode: position, pan_deg: "scan_pan(state_time, params.sweep_s)", tilt_deg: -5}
    on_enter:
      - {set: saved_pan, to: "Head.pan_deg"}
      - {set: saved_tilt, to: "Head.tilt_deg"}
      - {set: found, to: false}
      - {set: centred, to: false}
      - {set: in_view, to: false}
      - {set: own_seen, to: false}
      - {set: fixes, to: 0}
      - {set: whole_seen, to: false}
      - {set: left_seen, to: false}
      - {set: right_seen, to: false}
    transitions:
      # Done once the net was taken centred and whole, or it left the view with both its sides
      # seen (between the posts of a close net nothing of it may be in view).
      - {to: Recovering, when: "found and ((centred and whole_seen) or (not in_view and gap_seen())) and state_time > 0.3"}
      - {to: Recovering, when: "state_time >= params.sweep_s + 0.3"}
      # Every other step of the scan: note the bearings of the net and of our own goal. A goal
      # at the image border is seen in part: the net's bearing is kept once taken centred.
      - when: "true"
        do:
          - {set: in_view, to: "net_visible()"}
          - {set: net_pan, to: "net_visible() and not centred and net_bearing() or net_pan"}
          - {set: found, to: "found or net_visible()"}
          - {set: centred, to: "centred or (net_visible() and math.abs(net_x()) < 0.25)"}
          - {set: own_pan, to: "own_visible() and own_bearing() or own_pan"}
          - {set: own_seen, to: "own_seen or own_visible()"}
          - {set: left_pan, to: "net_side_in('left') and (left_seen and math.max(left_pan, net_bearing('left')) or net_bearing('left')) or left_pan"}
          - {set: left_seen, to: "left_seen or net_side_in('left')"}
          - {set: right_pan, to: "net_side_in('right') and (right_seen and math.min(right_pan, net_bearing('right')) or net_bearing('right')) or right_pan"}
          - {set: right_seen, to: "right_seen or net_side_in('right')"}
          - {set: whole_seen, to: "whole_seen or net_whole()"}
          # A pose from a goal's posts (either goal: ours also says where the robot is).
          - {set: pose_x, to: "Perception.pose_valid and mean(pose_x, Perception.pose_x) or pose_x"}
          - {set: pose_y, to: "Perception.pose_valid and mean(pose_y, Perception.pose_y) or pose_y"}
          - {set: pose_theta, to: "Perception.pose_valid and mean_deg(pose_theta, Perception.pose_theta_deg) or pose_theta"}
          - {set: fixes, to: "Perception.pose_valid and fixes + 1 or fixes"}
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
