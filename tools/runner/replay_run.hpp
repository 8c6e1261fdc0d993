// A replay run: the registered Perception component in an engine host on a ReplayRobot, one
// engine cycle per logged frame -- the same component and code path as on the robot. Used by
// `activa perceive`, the replay tests and the replay benchmark.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "platform/replay/replay_robot.hpp"
#include "primitives/perception_observer.hpp"
#include "primitives/perception_settings.hpp"
#include "tools/runner/engine_host.hpp"

namespace activa::tools {

struct ReplayRunOptions {
  platform::ReplayOptions frames;       // its camera is also the one Perception is told to use
  std::string calibration;              // empty: the simulator's
  std::string stimulus = "everything";  // one of Perception's stimulus choices
};

class ReplayRun {
 public:
  // Throws std::runtime_error ("file: message") when the robot config cannot be loaded, and
  // std::invalid_argument for a stimulus Perception does not know.
  explicit ReplayRun(const ReplayRunOptions& options);

  // Called for every frame Perception processed, with the vision pipeline that saw it (the
  // boxes, posts, horizon and class image the ports do not carry).
  void on_frame(std::function<void(const platform::Frame&, const perception::Vision&)> f) {
    on_frame_ = std::move(f);
  }

  enum class Outcome {
    Processed,     // the frame went through Perception
    BadFrame,      // the file could not be read: robot().error() says why
    NotProcessed,  // the cycle ran but Perception did not take the frame
    EngineError,   // the engine reported an error (errors())
    Done,          // no frames left
  };
  // Delivers the next frame and runs one engine cycle at its time.
  Outcome next();
  bool done() const { return robot_.done(); }

  Component& perception() { return *perception_; }
  double output(std::string_view name) const { return perception_->output(perception_->output_index(name)); }
  platform::ReplayRobot& robot() { return robot_; }
  EngineHost& host() { return host_; }
  // What the engine reported, "Perception: error: message", from the activation on.
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  // The services first: the host stops Perception before they go.
  platform::ReplayRobot robot_;
  perception::PerceptionSettings settings_;
  perception::PerceptionObserver observer_;
  std::function<void(const platform::Frame&, const perception::Vision&)> on_frame_;
  std::vector<std::string> errors_;
  bool processed_ = false;
  EngineHost host_;
  Component* perception_ = nullptr;
};

}  // namespace activa::tools
