# Annotated regions of the nao-2009 lab frames (dev split only: frames below 044), from which
# nao2009_lab.yaml is built:
#   build/activa calibrate primitives/vision/calibration/nao2009_lab.annotations.yaml \
#     --out primitives/vision/calibration/nao2009_lab.yaml
#     (frames from the shared dataset folder, see `frames:`; never copied into the repository)
# (library: activa::perception::calibrate_from_annotations; format in primitives/vision/calibrate.hpp).
# Coordinates are pixels of the 640x240 YUYV frames (the 320x240 previews' x times 2), inclusive.
# Ball ellipses are the labels-dev.tsv boxes shrunk by 15 % a side, so the blurred rim (half
# green) stays out. `none` regions are the red robot arms that look orange: their colours must
# stay unclassified, and so must the lab's wall above the
# carpet (it is dim green-grey in places). Every region was checked with per-region YUV percentiles.
version: 1
description: |
  The nao-2009 lab (B-Human 2009 log), from dev-split frames only (below 044); the eval split
  was never used.
size: [640, 240]
frames: ../../../../shared/datasets/nao-2009/frames   # relative to this file
classes:
  orange: {radius: 8, min_count: 1, shade: [0.7, 1.15]}  # the ball's shaded lower half: Y down to 0.7 at its own chroma (colour_table.cpp)
  green: {radius: 4, min_count: 3}
  white: {radius: 8, min_count: 1}
  blue: {radius: 8, min_count: 3}
  none: {radius: 4, min_count: 2}
detector:
  subsample: [2, 1]   # the log keeps every second row already: 320x240 cells
regions:
  - {frame: bh2009_img000.yuyv, class: orange, ellipse: [328, 141, 357, 157]}
  - {frame: bh2009_img007.yuyv, class: orange, ellipse: [298, 141, 327, 157]}
  - {frame: bh2009_img008.yuyv, class: orange, ellipse: [151, 202, 184, 218]}
  - {frame: bh2009_img010.yuyv, class: orange, ellipse: [145, 217, 176, 233]}
  - {frame: bh2009_img013.yuyv, class: orange, ellipse: [131, 225, 162, 237]}
  - {frame: bh2009_img015.yuyv, class: orange, ellipse: [107, 212, 140, 228]}
  - {frame: bh2009_img017.yuyv, class: orange, ellipse: [306, 137, 337, 153]}
  - {frame: bh2009_img019.yuyv, class: orange, ellipse: [259, 132, 292, 148]}
  - {frame: bh2009_img023.yuyv, class: orange, ellipse: [234, 127, 275, 146]}
  - {frame: bh2009_img026.yuyv, class: orange, ellipse: [398, 121, 439, 142]}
  - {frame: bh2009_img042.yuyv, class: orange, ellipse: [359, 211, 422, 234]}
  - {frame: bh2009_img043.yuyv, class: orange, ellipse: [303, 180, 362, 210]}
  - {frame: bh2009_img000.yuyv, class: green, box: [80, 175, 280, 215]}
  - {frame: bh2009_img000.yuyv, class: green, box: [400, 95, 600, 120]}
  - {frame: bh2009_img008.yuyv, class: green, box: [20, 140, 260, 170]}
  - {frame: bh2009_img008.yuyv, class: green, box: [520, 150, 630, 190]}
  - {frame: bh2009_img010.yuyv, class: green, box: [20, 160, 280, 185]}
  - {frame: bh2009_img010.yuyv, class: green, box: [500, 185, 630, 220]}
  - {frame: bh2009_img015.yuyv, class: green, box: [0, 150, 300, 170]}
  - {frame: bh2009_img029.yuyv, class: green, box: [100, 70, 600, 110]}
  - {frame: bh2009_img033.yuyv, class: green, box: [300, 70, 620, 110]}
  - {frame: bh2009_img037.yuyv, class: green, box: [220, 110, 560, 220]}
  - {frame: bh2009_img008.yuyv, class: blue, box: [226, 70, 230, 125]}
  - {frame: bh2009_img008.yuyv, class: blue, box: [466, 70, 470, 125]}
  - {frame: bh2009_img008.yuyv, class: blue, box: [240, 63, 456, 65]}
  - {frame: bh2009_img010.yuyv, class: blue, box: [211, 85, 219, 135]}
  - {frame: bh2009_img010.yuyv, class: blue, box: [451, 80, 459, 130]}
  - {frame: bh2009_img015.yuyv, class: blue, box: [178, 80, 189, 130]}
  - {frame: bh2009_img015.yuyv, class: blue, box: [418, 75, 429, 128]}
  - {frame: bh2009_img000.yuyv, class: white, box: [260, 234, 340, 237]}
  - {frame: bh2009_img000.yuyv, class: white, box: [160, 150, 221, 151]}
  - {frame: bh2009_img000.yuyv, class: white, box: [12, 174, 22, 182]}
  - {frame: bh2009_img029.yuyv, class: none, box: [60, 135, 360, 165]}
  - {frame: bh2009_img033.yuyv, class: none, box: [100, 130, 300, 170]}
  - {frame: bh2009_img033.yuyv, class: none, box: [40, 125, 160, 145]}
  - {frame: bh2009_img037.yuyv, class: none, box: [0, 170, 100, 215]}
  - {frame: bh2009_img042.yuyv, class: none, box: [0, 0, 200, 30]}  # wall
  - {frame: bh2009_img023.yuyv, class: none, box: [0, 0, 100, 25]}  # wall
  - {frame: bh2009_img008.yuyv, class: none, box: [0, 0, 100, 40]}  # wall
  - {frame: bh2009_img000.yuyv, class: none, box: [200, 5, 380, 50]}  # wall
  - {frame: bh2009_img015.yuyv, class: none, box: [0, 0, 150, 120]}  # wall
  - {frame: bh2009_img010.yuyv, class: none, box: [300, 10, 600, 60]}  # wall
  - {frame: bh2009_img029.yuyv, class: none, box: [300, 0, 400, 20]}  # wall
