// Building a colour calibration from annotated sample frames (paper 6.2; `activa calibrate`):
// a person marks regions (frame, class, box/ellipse/polygon) in a small YAML file; every pixel
// inside a region becomes a sample of its class. The report says how many pixels each class
// took and which table cells two classes both claim, so overlaps can be fixed at the source.
//
// Annotation file (see calibration/nao2009_lab.annotations.yaml):
//   version: 1
//   description: |            # optional: copied into the generated file's header
//     Colour calibration of ...
//   size: [640, 240]          # size of raw .yuyv frames (PNG/JPEG frames carry their own)
//   frames: ../some/dir       # optional: where the frames are, relative to this file
//   classes:                  # optional: table options of the generated calibration per class
//     orange: {radius: 8, min_count: 1}
//   detector: {...}           # optional: copied into the calibration (calibration format)
//   regions:
//     - {frame: bh2009_img000.yuyv, class: orange, ellipse: [x0, y0, x1, y1]}
//     - {frame: bh2009_img000.yuyv, class: green, box: [x0, y0, x1, y1]}
//     - {frame: bh2009_img008.yuyv, class: blue, polygon: [[x, y], [x, y], [x, y]]}
//     - {frame: top-000042.yuyv, class: orange, brush: [x, y, radius], grow: 12}
//     - {frame: top-000042.yuyv, class: green, brush: [x, y, radius], drag: [[x, y], [x, y]]}
// Coordinates are pixels of the frame's own grid (0..639 across a 640x240 frame), inclusive.
// `brush` is a stroke of the Manager's calibration brush (brush.hpp: the disc, swept through the
// `drag` points if given, grown by `grow` YUV units if given), the pixels it took in the session
// that saved the file.
// Class `none` marks colours that must stay unclassified (red robot arms that look orange).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "primitives/vision/calibration.hpp"
#include "primitives/vision/colour_table.hpp"

namespace activa::perception {

struct CalibrationReport {
  ColourCalibration calibration;                   // ready for format_calibration / Vision
  std::array<long, kColourClassCount> pixels{};    // sample pixels taken per class
  std::array<int, kColourClassCount> regions{};    // regions per class
  ColourTableStats table;                          // cells claimed, cells contested
  int frames = 0;                                  // distinct frames read
  std::string description;                         // the annotation file's `description`
};

// `frames_dir`: where the frames named in the file are; empty = the file's `frames:` key, or
// else the annotation file's own directory.
// Errors (unknown class, missing frame, region outside the frame, empty region, bad YAML) are
// file:line:col diagnostics, and no report.
Result<CalibrationReport> calibrate_from_annotations(const std::string& annotation_path, const std::string& frames_dir);

// The calibration file `activa calibrate` writes: a GENERATED header naming the annotation file
// (by its file name, so the text does not depend on where it was run from) and its description,
// then format_calibration(). The shipped calibrations are exactly this text.
std::string format_calibration_file(const CalibrationReport& r);

// A human-readable summary of the report, one line per class.
std::string format_report(const CalibrationReport& r);

}  // namespace activa::perception
