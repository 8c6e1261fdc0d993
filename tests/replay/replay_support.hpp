// Shared by the replay tests: where the nao-2009 dataset is (it stays in the shared folder and is
// never copied into the repository), its index and labels, and a harness that runs the registered
// Perception component through an Engine on a ReplayRobot -- the path `activa perceive` takes.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "platform/replay/replay_robot.hpp"
#include "primitives/perception_observer.hpp"
#include "tests/support/nao2009_dataset.hpp"
#include "primitives/perception_settings.hpp"
#include "primitives/vision/vision.hpp"

namespace activa::replay_test {

namespace fs = std::filesystem;

inline const std::string kCalibrationDir = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration";
using test::BallLabel;
using test::frame_path;
using test::IndexRow;
using test::kData;
using test::read_index;
using test::read_labels;
using test::read_tsv;

// Perception, as registered, in an Engine on a ReplayRobot; one engine cycle per frame.
class PerceptionOnReplay {
 public:
  PerceptionOnReplay(std::vector<std::string> files, int width, int height, const std::string& calibration,
                     const char* stimulus = "everything")
      : robot_(options(std::move(files), width, height)), engine_(clock_) {
    engine_.add_registered();
    settings_.calibration = calibration;
    observer_.on_frame = [this](const platform::Frame&, const perception::Vision& v) {
      processed_ = true;
      last_ = v.detections();
    };
    engine_.provide<platform::Robot>(&robot_);
    engine_.provide(&settings_);
    engine_.provide(&observer_);
    engine_.on_error([this](const Component&, const char* what) { errors_.push_back(what); });
    perception_ = engine_.find("Perception");
    perception_->set_input(perception_->input_index("camera"), 1);  // top: the camera of the log
    const std::array<std::string, 4> choices{"ball", "goals", "any_ball", "everything"};
    for (int i = 0; i < 4; ++i)
      if (choices[static_cast<std::size_t>(i)] == stimulus) perception_->set_input(perception_->input_index("stimulus"), i);
    engine_.activate(*perception_);
  }

  // The next frame's detections, or nullopt (robot().error() says why) for a bad file.
  std::optional<perception::Detections> next() {
    if (!robot_.advance()) return std::nullopt;
    clock_.set(seconds_to_nanos(robot_.time()));
    processed_ = false;
    engine_.cycle();
    if (!processed_) return std::nullopt;
    return last_;
  }
  double output(const char* name) const { return perception_->output(perception_->output_index(name)); }
  platform::ReplayRobot& robot() { return robot_; }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  static platform::ReplayOptions options(std::vector<std::string> files, int w, int h) {
    platform::ReplayOptions o;
    o.files = std::move(files);
    o.width = w;
    o.height = h;
    return o;
  }
  platform::ReplayRobot robot_;
  SimClock clock_;
  Engine engine_;
  perception::PerceptionSettings settings_;
  perception::PerceptionObserver observer_;
  Component* perception_ = nullptr;
  perception::Detections last_;
  bool processed_ = false;
  std::vector<std::string> errors_;
};

// build/activa next to this test binary (build/tests/activa_replay_tests), for end-to-end CLI
// tests; empty when it is not there.
inline std::string activa_binary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path bin = self.parent_path().parent_path() / "activa";
  return fs::exists(bin) ? bin.string() : std::string();
}

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout and stderr together
};

inline RunResult run_command(const std::string& cmd) {
  RunResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace activa::replay_test
