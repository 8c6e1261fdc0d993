# RoboCup SPL 2009 field. Metres. World frame: origin at the centre spot, +x towards the goal
# our player attacks, +y to its left, z up.
name: spl2009
length: 6.0                  # between the goal lines' centres
width: 4.0                   # between the side lines' centres
line_width: 0.05
border: 0.7                  # carpet beyond the lines
centre_circle_radius: 0.6    # outer radius
penalty_area:
  enabled: true
  depth: 0.6
  width: 2.2
  mark_distance: 1.8         # the penalty mark, from the goal line (penalty shots; the keeper's tests)
goal:
  width: 1.4                 # clear opening between the posts' inner edges
  height: 0.8
  depth: 0.4                 # the goal's back wall, for the ball to stop against
  post_diameter: 0.1
# Which colour stands at which end. Our forward attacks +x.
goals:
  plus_x: sky_blue           # the opponent goal our player attacks
  minus_x: yellow            # our own goal
ball:
  diameter: 0.065
  rolling_deceleration: 0.5  # m/s^2, constant part of rolling friction on the carpet
  damping: 0.3               # 1/s, speed-proportional part
  stop_speed: 0.005          # below this the ball is at rest
  restitution_post: 0.6
  restitution_robot: 0.35
  restitution_goal_net: 0.1
