# Simulator settings: time steps, camera image model and the rendered colours.
physics_dt: 0.005            # seconds; step(dt) is cut into sub-steps of at most this
pose_sample_period: 0.5      # seconds between pose samples in the event log

image:
  noise_sigma: 3.0           # per-pixel Gaussian noise, in 8-bit levels, on Y, U and V
  gain: 1.0                  # lighting: scales RGB (so Y, and U/V around 128)

# Rendered colours as RGB 0..255. The YUV (BT.601 full range, JPEG-style YCbCr with U = Cb, V = Cr;
# Y = .299R+.587G+.114B, U = 128+.564(B-Y), V = 128+.713(R-Y)) is what the frames carry
# (before noise and gain):
#   ball      RGB (255,110,  0) -> YUV (141,  49, 209)
#   carpet    RGB ( 40,140, 40) -> YUV ( 99,  95,  86)
#   line      RGB (250,250,250) -> YUV (250, 128, 128)
#   yellow    RGB (230,210, 20) -> YUV (194,  30, 153)
#   sky_blue  RGB ( 40,170,240) -> YUV (139, 185,  57)
#   wall      RGB (140,130,150) -> YUV (135, 136, 131)
# Every pair differs by >= 20 levels in some channel (> 6 sigma of the default noise);
# U (Cb) and V (Cr) alone separate ball, carpet, yellow and sky-blue; Y separates line and wall.
# (Printed and checked by the test Render.ColourClassesAreSeparableInYuv.)
colours:
  ball: [255, 110, 0]
  carpet: [40, 140, 40]
  line: [250, 250, 250]
  yellow: [230, 210, 20]
  sky_blue: [40, 170, 240]
  wall: [140, 130, 150]
  robot_body: [200, 200, 205]
  robot_shade: [160, 160, 170]
  team_red: [200, 30, 40]
  team_blue: [30, 60, 200]

# What makes the camera as hard as a real one (platform/sim/camera_realism.hpp); a scenario
# switches effects with camera_realism: {people: false, ...}. All on, Perception must still meet
# the targets of SimAccuracy.BallWithEveryCameraEffect; the ball's shaded side and the vignetted
# corners stay within the gains 0.5..1.3 that calibration/sim.yaml covers.
camera_realism:
  shading: {on: true, ball_underside: 0.7, specular: 0.5, shadow: 0.7}
  vignetting: {on: true, corner_brightness: 0.8}
  motion_blur: {on: true, exposure_time: 0.006, max_blur_px: 40}
  drift: {on: true, exposure: 0.08, white_balance: 0.03, period: 40}
  nets: {on: true, colour: [215, 215, 215], mesh: 0.1}
  robots: {on: true}
  people:
    on: true
    count: 6
    speed: 0.3
    clothes: [[200, 40, 40], [40, 60, 160], [230, 200, 60], [30, 30, 30], [240, 240, 240], [230, 100, 40]]
    trousers: [[30, 35, 60], [20, 20, 20], [150, 130, 100]]
