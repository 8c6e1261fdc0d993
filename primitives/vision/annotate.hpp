// A picture of what perception saw, for a person (`activa perceive --annotate DIR`): the
// segmented classes in false colour, the horizon, the blobs' boxes and the detections.
// Frames logged with every second row (640x240) are shown with each row twice.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "primitives/vision/vision.hpp"

namespace activa::perception {

// Writes a PNG of the last frame `vision` processed, the camera image on top and the class
// image below it, both at the frame's size. Returns an empty string or "file: message".
std::string write_annotation_png(const std::string& path, const YuyvView& frame, const Vision& vision);

// What the annotation draws over a frame, copied out of the pipeline so that it can be drawn
// later on another thread (the Manager's camera view). Copying reuses the storage.
struct Overlay {
  ClassImage classes;
  std::vector<Blob> blobs;
  Detections detections;
  void copy_from(const Vision& vision);
};

// What of the overlay is drawn (the Manager's camera page toggles them): the class image below
// the camera image (otherwise the camera image again), the blobs' boxes, the horizon, and the
// ball and goal detections.
// kKeepRows: a log with every second row stays as it is (half the pixels to encode and send;
// the calibration preview stretches it in the browser instead).
enum OverlayLayer : unsigned { kLayerClasses = 1, kLayerBlobs = 2, kLayerHorizon = 4, kLayerDetections = 8, kAllLayers = 15,
                               kKeepRows = 16 };

// The same picture as PNG bytes; without an overlay, the camera image alone. Empty if the
// frame cannot be drawn.
std::vector<std::uint8_t> annotation_png(const YuyvView& frame, const Overlay* overlay, unsigned layers = kAllLayers);

}  // namespace activa::perception
