#include "tools/runner/replay_run.hpp"

#include <stdexcept>

namespace activa::tools {
namespace {

void set_choice(Component& c, const char* input, std::string_view choice) {
  const int i = c.input_index(input);
  const int v = i < 0 ? -1 : c.inputs()[static_cast<std::size_t>(i)].choice_index(choice);
  if (v < 0) throw std::invalid_argument(c.name() + ": no " + input + " '" + std::string(choice) + "'");
  c.set_input(i, v);
}

}  // namespace

ReplayRun::ReplayRun(const ReplayRunOptions& o) : robot_(o.frames), settings_{o.calibration, {}} {
  observer_.on_frame = [this](const platform::Frame& f, const perception::Vision& v) {
    processed_ = true;
    if (on_frame_) on_frame_(f, v);
  };
  Engine& engine = host_.engine();
  engine.on_error([this](const Component& c, const char* what) { errors_.push_back(c.name() + ": error: " + what); });
  perception_ = engine.find("Perception");
  if (!perception_) throw std::runtime_error("error: no Perception component is registered");
  set_choice(*perception_, "camera", o.frames.camera == platform::CameraId::Top ? "top" : "bottom");
  set_choice(*perception_, "stimulus", o.stimulus);
  host_.attach(robot_);
  engine.provide(&settings_);
  engine.provide(&observer_);
  host_.start(*perception_, seconds_to_nanos(robot_.time()));
}

ReplayRun::Outcome ReplayRun::next() {
  if (robot_.done()) return Outcome::Done;
  if (!robot_.advance()) return Outcome::BadFrame;
  processed_ = false;
  const std::size_t errors_before = errors_.size();
  host_.cycle(seconds_to_nanos(robot_.time()));
  if (errors_.size() > errors_before) return Outcome::EngineError;
  // Each frame is 1/fps after the last and Perception runs at that rate: it is due every cycle.
  return processed_ ? Outcome::Processed : Outcome::NotProcessed;
}

}  // namespace activa::tools
