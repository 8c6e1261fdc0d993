#include "primitives/vision/vision.hpp"

#include <utility>

namespace activa::perception {

Vision::Vision() = default;

Diagnostics Vision::load_calibration(const std::string& path) {
  auto cal = load_calibration_file(path);
  if (cal) set_calibration(*cal.value);
  return std::move(cal.diagnostics);
}

ColourTableStats Vision::set_calibration(const ColourCalibration& cal) {
  cal_ = cal;
  return table_.build(cal_);
}

void Vision::adopt(ColourCalibration& cal, ColourTable& table) {
  std::swap(cal_, cal);
  std::swap(table_, table);
}

const Detections& Vision::process(const std::uint8_t* yuyv, std::size_t bytes, int width, int height,
                                  Stimulus which) {
  det_.ball = det_.yellow_goal = det_.blue_goal = Detection{};
  det_.balls.fill(Detection{});
  det_.ball_count = 0;
  det_.width = width;
  det_.height = height;
  det_.stimulus = which;
  const YuyvView img{yuyv, width, height};
  det_.error = img.check(bytes);
  if (!det_.error.empty()) {
    det_.horizon.valid = false;
    return det_;
  }
  const DetectorParams& p = cal_.detector;
  seg_.classify(img, table_, p.step_x, p.step_y);
  horizon_finder_.find(seg_.image(), p, det_.horizon);

  ClassMask mask = 0;
  switch (which) {
    case Stimulus::Ball: mask = mask_of(ColourClass::Orange); break;
    case Stimulus::Goals: mask = mask_of(ColourClass::Yellow) | mask_of(ColourClass::Blue); break;
    case Stimulus::AnyBall: mask = ~mask_of(ColourClass::Green) & ((ClassMask{1} << kColourClassCount) - 1); break;
    case Stimulus::Everything:
      mask = mask_of(ColourClass::Orange) | mask_of(ColourClass::Yellow) | mask_of(ColourClass::Blue);
      break;
  }
  seg_.find_blobs(mask, 2);
  const auto blobs = seg_.blobs();
  const ClassImage& ci = seg_.image();
  if (which != Stimulus::Goals) {
    det_.ball_count = detect_balls(blobs, ci, det_.horizon, p, which == Stimulus::AnyBall, det_.balls);
    if (det_.ball_count > 0) det_.ball = det_.balls[0];
  }
  if (which == Stimulus::Goals || which == Stimulus::Everything) {
    det_.yellow_goal = detect_goal(ColourClass::Yellow, blobs, ci, det_.horizon, p);
    det_.blue_goal = detect_goal(ColourClass::Blue, blobs, ci, det_.horizon, p);
    refine_post_feet(det_.yellow_goal, img, table_, ci.step_y);
    refine_post_feet(det_.blue_goal, img, table_, ci.step_y);
  }
  return det_;
}

}  // namespace activa::perception
