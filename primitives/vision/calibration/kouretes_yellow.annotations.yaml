# Annotated regions of the one yellow-goal image from another lab (kouretes/Monas photo.png,
# dev split), from which kouretes_yellow.yaml is built: another venue, another light, so its own
# calibration (paper 6.2). The image stays in the shared dataset folder (see `frames:`).
# Coordinates are pixels of the 640x480 image, inclusive; each region was checked with per-region
# YUV percentiles. The crossbar is left out (its rim blends with the pink wall).
#   build/activa calibrate primitives/vision/calibration/kouretes_yellow.annotations.yaml \
#     --out primitives/vision/calibration/kouretes_yellow.yaml
version: 1
description: |
  The kouretes lab (one 640x480 image with a yellow goal), calibrated from that image alone.
frames: ../../../../shared/datasets/nao-2009/previews   # relative to this file
classes:
  orange: {radius: 8, min_count: 1}
  green: {radius: 6, min_count: 2}
  white: {radius: 6, min_count: 1}
  yellow: {radius: 8, min_count: 1}
  none: {radius: 4, min_count: 2}
detector:
  subsample: [2, 2]
regions:
  - {frame: kouretes_yellow_goal.png, class: yellow, box: [233, 90, 238, 165]}   # left post
  - {frame: kouretes_yellow_goal.png, class: yellow, box: [390, 90, 395, 165]}   # right post
  - {frame: kouretes_yellow_goal.png, class: orange, ellipse: [476, 272, 488, 283]}  # labelled ball
  - {frame: kouretes_yellow_goal.png, class: orange, ellipse: [392, 252, 404, 264]}  # the other ball
  - {frame: kouretes_yellow_goal.png, class: green, box: [100, 300, 600, 460]}
  - {frame: kouretes_yellow_goal.png, class: green, box: [100, 190, 350, 220]}
  - {frame: kouretes_yellow_goal.png, class: white, box: [150, 232, 350, 232]}
  - {frame: kouretes_yellow_goal.png, class: white, box: [430, 212, 470, 213]}
  - {frame: kouretes_yellow_goal.png, class: none, box: [0, 0, 200, 150]}      # pink wall
  - {frame: kouretes_yellow_goal.png, class: none, box: [250, 100, 380, 160]}  # wall inside the goal
  - {frame: kouretes_yellow_goal.png, class: none, box: [490, 20, 630, 150]}   # dark furniture
