// The Manager's colour calibration (paper 6.2, Fig. 27): frames taken from the cameras, brush
// strokes on them (a class, a disc, optionally grown by a YUV threshold; class `none` for the
// colours that must stay unclassified), undo and redo of every stroke, the lookup table built
// from all strokes after each one -- on the requesting thread, never on the control loop --
// with a segmentation preview of any frame, Apply (the table handed to the running Perception
// through perception::CalibrationSwap, taken between two frames) and Save: the frames, the
// annotation file (`brush` regions, calibrate.hpp) and the calibration `activa calibrate`
// generates from it, so the file regenerates the very table the session showed.
//
// Every call locks the session; the server's threads may call them at any time.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "platform/robot.hpp"
#include "primitives/vision/brush.hpp"
#include "primitives/vision/colour_samples.hpp"
#include "primitives/vision/vision.hpp"

namespace activa::perception {
class CalibrationSwap;
}

namespace activa::manager {

class CalibrationSession {
 public:
  static constexpr std::size_t kMaxFrames = 32;     // ~10 MB of 640x240 frames
  static constexpr std::size_t kMaxStrokes = 4096;

  // `dir`: where Save writes (empty: Save is refused); `swap`: where Apply hands the table
  // (null: Apply is refused).
  CalibrationSession(std::string dir, perception::CalibrationSwap* swap);

  struct FrameInfo {
    std::string name;  // "<camera>-<seq>", also the saved file's stem
    platform::CameraId camera;
    int width = 0, height = 0;
    int strokes = 0;
  };
  struct Status {
    std::vector<FrameInfo> frames;
    int strokes = 0, undoable = 0, redoable = 0;
    std::array<long, perception::kColourClassCount> pixels{};  // sample pixels per class
    perception::ColourTableStats table;
    double build_ms = 0;  // the last table build
    std::uint64_t applied = 0, offered = 0;
    std::string dir;
  };

  // Adds a frame to draw on (a frame already held, by camera and seq, is not added twice).
  // The name, or an error when the session holds kMaxFrames.
  Result<std::string> add_frame(platform::Frame frame);
  // A stroke on a held frame: a click, or a drag through the points of `drag` after the brush's
  // centre (one stroke, undone as one). Errors: unknown frame, centre or a drag point outside
  // it, radius or grow out of range, too many drag points or strokes. The redo history goes.
  Result<long> stroke(const std::string& frame, perception::ColourClass cls, const perception::Brush& brush,
                      const std::vector<perception::Pixel>& drag = {});
  bool undo();
  bool redo();
  void reset();  // no frames, no strokes, settings kept

  // Table options and detector thresholds (the calibration format's `classes` and `detector`
  // keys, calibration.hpp), as YAML; boxes and samples in it are kept as they are. A file with
  // errors is refused (file:line:col) and the previous settings stay.
  Diagnostics set_settings(const std::string& yaml, const std::string& file_name);

  Status status() const;
  // PNG of a held frame with the segmentation by the session's current table (camera image on
  // top, classes, blobs and detections below), or nullopt for an unknown frame.
  std::optional<std::vector<std::uint8_t>> preview(const std::string& frame);
  // The current calibration (settings + strokes' samples), in the calibration format.
  perception::ColourCalibration calibration() const;

  // Hands the current table to the running Perception. The offer's number, or an error.
  Result<std::uint64_t> apply();
  // A calibration file of someone's (YAML text): checked, built here and applied; with an error
  // it is refused (file:line:col) and the running table stays.
  Result<std::uint64_t> apply_file(const std::string& yaml, const std::string& file_name);

  struct Saved {
    std::string calibration, annotations, frames_dir;  // paths written
    std::string report;                                  // `activa calibrate`'s report
  };
  // Writes <dir>/<name>.frames/*.yuyv, <dir>/<name>.annotations.yaml and <dir>/<name>.yaml
  // (generated from the annotations by calibrate_from_annotations). `name`: letters, digits,
  // '_' and '-', at most 64. Every stroked frame must have one size (the annotation's `size`).
  Result<Saved> save(const std::string& name);

 private:
  struct Held {
    FrameInfo info;
    platform::Frame frame;
  };
  struct Stroke {
    std::size_t frame;  // index into frames_
    perception::ColourClass cls;
    perception::Brush brush;
    std::vector<perception::Pixel> drag;
    perception::ColourSamples samples;
    long pixels = 0;
  };
  void rebuild();  // under mutex_
  perception::ColourCalibration calibration_locked() const;
  std::string annotations_text(const std::string& frames_dir, int width, int height) const;

  const std::string dir_;
  perception::CalibrationSwap* const swap_;
  mutable std::mutex mutex_;
  perception::ColourCalibration settings_;
  std::vector<Held> frames_;
  std::vector<Stroke> strokes_, redo_;
  perception::Vision vision_;  // holds the current table; also segments the previews
  perception::ColourTableStats stats_;
  double build_ms_ = 0;
};

}  // namespace activa::manager
