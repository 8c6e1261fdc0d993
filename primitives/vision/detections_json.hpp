// One frame's detections as the JSON line of `activa perceive` (issue 7):
// {"frame": ..., "ball": {"visible", "cx", "cy", "x0", "y0", "x1", "y1", "x", "y"},
//  "balls": [...], "blue_goal": {... "posts": {"left": [x, y], "right": [x, y]} or null},
//  "yellow_goal": {...}, "horizon": {"valid", "points": [[x, y], ...]}, "error": ...}
// Pixels are in the input image's own grid; x/y are the paper's normalised coordinates.
#pragma once

#include <string>

#include "primitives/vision/detection.hpp"

namespace activa::perception {

std::string detections_json(const Detections& d, const std::string& frame_name);

}  // namespace activa::perception
