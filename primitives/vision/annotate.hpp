// A picture of what perception saw, for a person (`activa perceive --annotate DIR`): the
// segmented classes in false colour, the horizon, the blobs' boxes and the detections.
// Frames logged with every second row (640x240) are shown with each row twice.
#pragma once

#include <string>

#include "primitives/vision/vision.hpp"

namespace activa::perception {

// Writes a PNG of the last frame `vision` processed, the camera image on top and the class
// image below it, both at the frame's size. Returns an empty string or "file: message".
std::string write_annotation_png(const std::string& path, const YuyvView& frame, const Vision& vision);

}  // namespace activa::perception
