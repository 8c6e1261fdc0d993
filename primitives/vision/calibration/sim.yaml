# Colour calibration for the embedded simulator (activa perception, format version 1).
#
# Format (all keys optional except `classes`):
#   version: 1
#   classes:                 # colour classes: orange (ball), green (carpet), white (lines),
#     <class>:               #   yellow (yellow goal), blue (sky-blue goal); aliases: ball,
#                            #   carpet, line, sky-blue; and none: colours that must stay
#                            #   unclassified (robots, walls, red arms that look orange)
#       boxes:               # YUV ranges, inclusive, each channel optional (default 0..255);
#         - {y: [lo, hi], u: [lo, hi], v: [lo, hi]}   # claimed outright
#       yuv:                 # sample pixels [y, u, v] or [y, u, v, count]
#         - [146, 45, 205]
#       rgb:                 # sample colours [r, g, b] (or with a count), converted with BT.601
#         - [255, 120, 0]
#       radius: 12           # YUV units: each sample claims the values within this distance
#                            #   per channel (default 8)
#       min_count: 1         # a value needs this many sample pixels to count (noise gate)
#       shade: [0.7, 1.15]   # each sample also counts at its Y times these gains (U, V kept):
#                            #   the shaded and the lit side of a ball (default [1, 1]: off)
#   detector:                # the blob rules' thresholds for this venue (paper 6.2's
#     subsample: [2, 2]      #   "recognition values"); names as in detector_params.hpp
#     ball_min_pixels: 12
#
# The lookup table quantises YUV to 6 bits a channel (steps of 4). Where classes overlap, boxes
# win over samples, and among samples the class with more sample pixels nearby wins; overlaps
# are counted when the table is built (`activa calibrate` reports them).
#
# The simulator (platform/sim/renderer.cpp) renders flat colours, scales them by a lighting
# gain (Y by g, U and V around 128 by g) and adds Gaussian noise (sigma 3). Each class is given
# as its colour from platform/config/sim_default.yaml at gains 0.5 to 1.3, so shaded or brighter
# scenes still match; `none` holds the wall and team-band colours so no class claims them.
# Test ColourTable.SimCalibrationMatchesThePlatformColours checks this file against
# platform/config/sim_default.yaml.
version: 1
classes:
  orange:
    radius: 12
    yuv:  # [y, u, v]: RGB(255, 110, 0) at gains 0.5..1.3
      - [70, 88, 169]
      - [84, 80, 177]
      - [99, 72, 185]
      - [113, 64, 193]
      - [127, 57, 201]
      - [141, 49, 209]
      - [155, 41, 218]
      - [169, 33, 226]
      - [183, 25, 234]
  green:
    radius: 12
    yuv:  # [y, u, v]: RGB(40, 140, 40) at gains 0.5..1.3
      - [49, 111, 107]
      - [59, 108, 103]
      - [69, 105, 99]
      - [79, 102, 95]
      - [89, 98, 90]
      - [99, 95, 86]
      - [109, 92, 82]
      - [118, 88, 78]
      - [128, 85, 74]
  white:  # not below gain 0.7 (darker greys are the wall's); samples every 0.05 of gain
    radius: 8
    yuv:  # [y, u, v]: RGB(250, 250, 250) at gains 0.7..1.3
      - [175, 128, 128]
      - [188, 128, 128]
      - [200, 128, 128]
      - [212, 128, 128]
      - [225, 128, 128]
      - [238, 128, 128]
      - [250, 128, 128]
      - [255, 128, 128]
  yellow:
    radius: 12
    yuv:  # [y, u, v]: RGB(230, 210, 20) at gains 0.5..1.3
      - [97, 79, 141]
      - [117, 69, 143]
      - [136, 59, 146]
      - [155, 49, 148]
      - [175, 40, 151]
      - [194, 30, 153]
      - [214, 20, 156]
      - [233, 10, 159]
      - [253, 0, 161]
  blue:
    radius: 12
    yuv:  # [y, u, v]: RGB(40, 170, 240) at gains 0.5..1.3
      - [70, 156, 93]
      - [83, 162, 86]
      - [97, 168, 79]
      - [111, 174, 71]
      - [125, 179, 64]
      - [139, 185, 57]
      - [153, 191, 50]
      - [167, 196, 43]
      - [181, 202, 36]
  none:  # wall and team bands; grey robots are left alone (at some gain they have a line's colour)
    radius: 8
    yuv:  # [y, u, v]: RGB(140, 130, 150), RGB(200, 30, 40), RGB(30, 60, 200) at gains 0.6..1.2
      - [81, 133, 130]
      - [108, 135, 131]
      - [135, 136, 131]
      - [162, 138, 132]
      - [49, 114, 178]
      - [66, 109, 195]
      - [82, 104, 212]
      - [98, 100, 229]
      - [40, 173, 112]
      - [54, 188, 107]
      - [67, 203, 102]
      - [80, 218, 96]
detector:
  subsample: [2, 2]
