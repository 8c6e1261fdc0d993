# Colour calibration for the embedded simulator (activa perception, format version 1).
#
# Format (all keys optional except `classes`):
#   version: 1
#   classes:                 # colour classes: orange (ball), green (carpet), white (lines),
#     <class>:               #   yellow (yellow goal), blue (sky-blue goal); aliases: ball,
#                            #   carpet, line, sky-blue
#       boxes:               # YUV ranges, inclusive, each channel optional (default 0..255);
#         - {y: [lo, hi], u: [lo, hi], v: [lo, hi]}   # claimed outright
#       yuv:                 # sample pixels [y, u, v] or [y, u, v, count]
#         - [146, 45, 205]
#       rgb:                 # sample colours [r, g, b] (or with a count), converted with BT.601
#         - [255, 120, 0]
#       radius: 12           # YUV units: each sample claims the values within this distance
#                            #   per channel (default 8)
#       min_count: 1         # a value needs this many sample pixels to count (noise gate)
#   detector:                # the blob rules' thresholds for this venue (paper 6.2's
#     subsample: [2, 2]      #   "recognition values"); names as in detector_params.hpp
#     ball_min_pixels: 12
#
# The lookup table quantises YUV to 6 bits a channel (steps of 4). Where classes overlap, boxes
# win over samples, and among samples the class with more sample pixels nearby wins; overlaps
# are counted when the table is built (`activa calibrate` reports them).
#
# The simulator renders flat colours with lighting and noise: each class is given as its
# nominal colour at several brightnesses (0.5 to 1.1 of nominal), so shaded sides still match.
# Nominal colours: orange RGB(255,120,0), green (30,140,50), white (240,240,240),
# yellow (240,220,30), sky-blue (60,160,230).
version: 1
classes:
  orange:
    radius: 12
    rgb:
      - [128, 60, 0]
      - [153, 72, 0]
      - [178, 84, 0]
      - [204, 96, 0]
      - [230, 108, 0]
      - [255, 120, 0]
      - [255, 132, 0]
  green:
    radius: 12
    rgb:
      - [15, 70, 25]
      - [18, 84, 30]
      - [21, 98, 35]
      - [24, 112, 40]
      - [27, 126, 45]
      - [30, 140, 50]
      - [33, 154, 55]
  white:
    radius: 12
    rgb:
      - [120, 120, 120]
      - [144, 144, 144]
      - [168, 168, 168]
      - [192, 192, 192]
      - [216, 216, 216]
      - [240, 240, 240]
      - [255, 255, 255]
  yellow:
    radius: 12
    rgb:
      - [120, 110, 15]
      - [144, 132, 18]
      - [168, 154, 21]
      - [192, 176, 24]
      - [216, 198, 27]
      - [240, 220, 30]
      - [255, 242, 33]
  blue:
    radius: 12
    rgb:
      - [30, 80, 115]
      - [36, 96, 138]
      - [42, 112, 161]
      - [48, 128, 184]
      - [54, 144, 207]
      - [60, 160, 230]
      - [66, 176, 253]
detector:
  subsample: [2, 2]
