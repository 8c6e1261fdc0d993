// A colour calibration: per colour class the YUV boxes and sample colours that define it, plus
// the detector thresholds for the venue. Parsed from YAML (format: calibration/sim.yaml's
// header) with every problem reported as file:line:col; the lookup table is built from it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "primitives/vision/colour_class.hpp"
#include "primitives/vision/detector_params.hpp"
#include "primitives/vision/image.hpp"

namespace YAML {
class Node;
}
namespace activa {
class YamlReader;
}

namespace activa::perception {

struct YuvBox {  // inclusive ranges
  std::array<std::uint8_t, 3> lo{0, 0, 0};
  std::array<std::uint8_t, 3> hi{255, 255, 255};
};

struct ColourSample {
  Yuv yuv;
  std::uint32_t count = 1;  // weight: how many pixels had this value
};

struct ClassCalibration {
  std::vector<YuvBox> boxes;          // claimed outright
  std::vector<ColourSample> samples;  // claimed with a neighbourhood of `radius`
  int radius = 8;                     // YUV units (Chebyshev), rounded to table cells
  std::uint32_t min_count = 1;        // samples a table cell needs before it counts (noise gate)
  // Shading: each sample also stands for its luminance scaled by gains [shade_lo, shade_hi] at
  // its own U and V, so the shaded half of a ball is its class even where only its lit half was
  // annotated. Luminance only: on the nao-2009 dev balls the lower half is darker (Y ~140 -> 120)
  // at the same chroma (|U, V| ~60), while scaling U and V too would reach the dark red of robot
  // arms, whose hue is ~18 degrees off the ball's. 1, 1 = off.
  double shade_lo = 1.0, shade_hi = 1.0;
};

struct ColourCalibration {
  std::string source;  // file name, for messages
  std::array<ClassCalibration, kColourClassCount> classes{};  // [0] (None) unused
  DetectorParams detector;
};

// Parse a calibration. Never throws: every problem comes back as a diagnostic.
Result<ColourCalibration> parse_calibration(const std::string& yaml_text, const std::string& file_name);
Result<ColourCalibration> load_calibration_file(const std::string& path);

// The same on an already loaded YAML mapping, for files that embed calibration sections
// (annotation files): `extra_keys` are allowed besides version/classes/detector. Returns false
// (diagnostics in `reader`) on any error.
bool parse_calibration_node(const YAML::Node& root, YamlReader& reader, const std::set<std::string>& extra_keys,
                            bool classes_required, ColourCalibration& cal);

// Writes a calibration in the same format (used by calibrate_from_annotations).
std::string format_calibration(const ColourCalibration& cal, const std::string& header_comment);

}  // namespace activa::perception
