# BAD: a typo in an optional key (noise_period) must not pass silently.
# Nao v3.x body with the v3.2 head (the robot of the paper, RoboCup SPL 2009).
# Units: metres, seconds; angles in degrees (converted to radians on load), speeds in rad/s.
# Sources: Aldebaran (robot maker's) documentation as reproduced in team code
# (e.g. NaoTH NaoInfo: NeckOffsetZ 126.5 mm, HipOffsetY 50, HipOffsetZ 85, ThighLength 100,
# TibiaLength 102.74, FootHeight 45.11 mm); camera mounts and FoV from the head 3.2 datasheet.
name: nao_v32

body:
  neck_offset_z: 0.1265     # torso origin -> HeadYaw/HeadPitch axis
  hip_offset_y: 0.050       # torso origin -> hip, sideways
  hip_offset_z: 0.085       # torso origin -> hip, down
  thigh_length: 0.100
  tibia_length: 0.10274
  foot_height: 0.04511      # ankle axis -> sole
  toe_length: 0.100         # ankle axis -> toe tip, forward (sole ~0.16 m long)
  heel_length: 0.055        # ankle axis -> heel, backward
  foot_radius: 0.035        # half the foot's width/thickness, for kick contact (a capsule)
  collision_radius: 0.10    # the body on the floor as a circle (feet and shins), for ball/robot contact
  height: 0.573             # for rendering other robots as boxes
  width: 0.27
  depth: 0.20
  fallen_torso_height: 0.06 # torso origin above the floor when lying
  # The standing torso height is not a constant here: it follows from the standing posture
  # below through the leg chain (hip -> knee -> ankle -> sole), ~0.315 m for the posture given.

cameras:
  width: 640
  height: 480
  fps: 30
  switch_latency: 0.070     # selecting the other camera: no frames for this long (paper: ~70 ms)
  top:
    position: [0.0539, 0.0, 0.0679]   # in the head-pitch frame
    pitch: 0.0                        # degrees, down positive
    hfov: 47.8
    vfov: 36.8
  bottom:
    position: [0.0488, 0.0, 0.02381]
    pitch: 40.0
    hfov: 47.8
    vfov: 36.8

# min/max in degrees, max_speed in rad/s (no-load motor speeds of the v3 documentation, rounded).
joints:
  HeadYaw:        {min: -119.5, max: 119.5, max_speed: 8.26}
  HeadPitch:      {min: -38.5,  max: 29.5,  max_speed: 7.19}
  LShoulderPitch: {min: -119.5, max: 119.5, max_speed: 8.26}
  LShoulderRoll:  {min: 0.0,    max: 94.5,  max_speed: 7.19}
  LElbowYaw:      {min: -119.5, max: 119.5, max_speed: 8.26}
  LElbowRoll:     {min: -89.5,  max: 0.0,   max_speed: 7.19}
  LHipYawPitch:   {min: -65.62, max: 42.44, max_speed: 4.16}
  LHipRoll:       {min: -21.74, max: 45.29, max_speed: 4.16}
  LHipPitch:      {min: -101.63, max: 27.73, max_speed: 6.40}
  LKneePitch:     {min: -5.29,  max: 121.04, max_speed: 6.40}
  LAnklePitch:    {min: -68.15, max: 52.86, max_speed: 6.40}
  LAnkleRoll:     {min: -44.06, max: 22.79, max_speed: 4.16}
  RShoulderPitch: {min: -119.5, max: 119.5, max_speed: 8.26}
  RShoulderRoll:  {min: -94.5,  max: 0.0,   max_speed: 7.19}
  RElbowYaw:      {min: -119.5, max: 119.5, max_speed: 8.26}
  RElbowRoll:     {min: 0.0,    max: 89.5,  max_speed: 7.19}
  RHipYawPitch:   {min: -65.62, max: 42.44, max_speed: 4.16}
  RHipRoll:       {min: -45.29, max: 21.74, max_speed: 4.16}
  RHipPitch:      {min: -101.63, max: 27.73, max_speed: 6.40}
  RKneePitch:     {min: -5.29,  max: 121.04, max_speed: 6.40}
  RAnklePitch:    {min: -68.15, max: 52.86, max_speed: 6.40}
  RAnkleRoll:     {min: -22.79, max: 44.06, max_speed: 4.16}

# Degrees. The walk engine's stance; also the target posture a get-up must end in.
standing_posture:
  HeadYaw: 0
  HeadPitch: 0
  LShoulderPitch: 90
  LShoulderRoll: 10
  LElbowYaw: -90
  LElbowRoll: -30
  RShoulderPitch: 90
  RShoulderRoll: -10
  RElbowYaw: 90
  RElbowRoll: 30
  LHipYawPitch: 0
  LHipRoll: 0
  LHipPitch: -25
  LKneePitch: 50
  LAnklePitch: -25
  LAnkleRoll: 0
  RHipYawPitch: 0
  RHipRoll: 0
  RHipPitch: -25
  RKneePitch: 50
  RAnklePitch: -25
  RAnkleRoll: 0

# Degrees. Where the limbs end up after a fall (limp).
lying_posture:
  LShoulderPitch: 60
  RShoulderPitch: 60
  LHipPitch: -10
  RHipPitch: -10
  LKneePitch: 10
  RKneePitch: 10

# The NaoQi walk of 2009 (omnidirectional walk): about 10 cm/s forward, 5 cm/s sideways, 0.5 rad/s.
walk:
  max_forward: 0.10
  max_sideways: 0.05
  max_turn: 0.50
  max_accel_forward: 0.25     # m/s^2; the walk engine ramps speed over a few steps
  max_accel_sideways: 0.15
  max_accel_turn: 1.5         # rad/s^2
  # Execution noise: the body moves by the commanded velocity times (1 + N(0, sigma)), re-drawn
  # every noise_period seconds (foot slip); plus a small absolute drift.
  noise_relative: 0.08
  noise_turn_drift: 0.02      # rad/s sigma
  noise_perod: 0.5

fall:
  duration: 0.6               # seconds from upright to lying
  collision_speed: 0.30       # m/s approach speed into another robot or a post that makes us fall
  # Get-up criterion (documented in motions/README.md). A sequence played while lying gets the
  # robot up iff: (1) both ShoulderPitch joints reach the side's push angle at some keyframe,
  # (front: <= front_push_max, arms pointing at the floor under the chest; back: >= back_push_min,
  # arms behind the torso), and (2) its last keyframes match the standing posture for every
  # hip, knee and ankle pitch joint within posture_tolerance. The torso rises over the second half.
  front_push_max: 30.0
  back_push_min: 100.0
  posture_tolerance: 15.0

kick:
  # Ball speed after contact = gain * foot speed (horizontal), along the foot's velocity,
  # capped at max_ball_speed. Contact when the ball touches the foot capsule.
  gain: 1.6
  max_ball_speed: 4.0
  min_foot_speed: 0.15        # slower contact is a push (collision), not a kick

sonar:
  max_range: 2.55
  min_range: 0.25
  angle: 20.0                 # degrees; each sonar points this far left/right of forward
  cone: 30.0                  # half-opening, degrees
