# A seed for fuzz_calibration: regions on the 64x48 frame the target writes next to the file.
version: 1
description: a synthetic frame
size: [64, 48]
classes:
  orange: {radius: 8, min_count: 1}
detector:
  subsample: [1, 1]
regions:
  - {frame: frame.yuyv, class: orange, ellipse: [10, 10, 20, 18]}
  - {frame: frame.yuyv, class: green, box: [0, 30, 63, 47]}
  - {frame: frame.yuyv, class: none, polygon: [[40, 5], [60, 5], [50, 20]]}
