// The vision pipeline behind the Perception component, as one object: calibration -> lookup
// table -> segmentation -> horizon -> blob rules. Only the requested stimulus is computed
// (paper 5.1). All buffers live here and are reused, so process() does not allocate once the
// first frame of a size has been seen.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "platform/robot.hpp"
#include "primitives/vision/calibration.hpp"
#include "primitives/vision/colour_table.hpp"
#include "primitives/vision/detection.hpp"
#include "primitives/vision/detector.hpp"
#include "primitives/vision/horizon.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

class Vision {
 public:
  Vision();  // an empty table: nothing is classified until a calibration is set

  // Loads and applies a calibration file. On failure the previous calibration stays in use
  // and the diagnostics say why (empty: applied).
  Diagnostics load_calibration(const std::string& path);
  ColourTableStats set_calibration(const ColourCalibration& cal);
  // Takes a calibration whose table was built elsewhere (off the control loop: an O(1) swap,
  // no build); `cal` and `table` get the previous ones, to be freed elsewhere too.
  void adopt(ColourCalibration& cal, ColourTable& table);

  // Processes one YUYV frame. Bad input (null, odd width, wrong byte count) gives a result
  // with `error` set and nothing visible.
  const Detections& process(const std::uint8_t* yuyv, std::size_t bytes, int width, int height, Stimulus which);
  const Detections& process(const platform::Frame& frame, Stimulus which) {
    return process(frame.yuyv.data(), frame.yuyv.size(), frame.width, frame.height, which);
  }

  const Detections& detections() const { return det_; }
  const Segmenter& segmenter() const { return seg_; }  // class image and blobs of the last frame
  const ColourTable& table() const { return table_; }
  const ColourCalibration& calibration() const { return cal_; }
  DetectorParams& params() { return cal_.detector; }  // tuning at run time

 private:
  ColourCalibration cal_;
  ColourTable table_;
  Segmenter seg_;
  HorizonFinder horizon_finder_;
  Detections det_;
};

}  // namespace activa::perception
