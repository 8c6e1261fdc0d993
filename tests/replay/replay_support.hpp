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

#include "engine/engine.hpp"
#include "platform/replay_robot.hpp"
#include "primitives/perception/perception_observer.hpp"
#include "primitives/perception/perception_settings.hpp"
#include "primitives/perception/vision.hpp"

namespace activa::replay_test {

namespace fs = std::filesystem;

inline const std::string kData = std::string(ACTIVA_SOURCE_DIR) + "/../shared/datasets/nao-2009";
inline const std::string kCalibrationDir = std::string(ACTIVA_SOURCE_DIR) + "/primitives/perception/calibration";

#define ACTIVA_SKIP_WITHOUT_DATASET()                                                                           \
  do {                                                                                                          \
    if (!std::filesystem::exists(::activa::replay_test::kData + "/INDEX.tsv"))                                  \
      GTEST_SKIP() << "shared dataset not found at " << ::activa::replay_test::kData << ": skipping";          \
  } while (0)

inline std::vector<std::vector<std::string>> read_tsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    rows.push_back(cols);
  }
  return rows;
}

struct IndexRow {
  std::string frame, split, ball, blue_goal, what;
};

// The bh2009 frames of INDEX.tsv (the yellow-goal image has no YUYV frame).
inline std::vector<IndexRow> read_index() {
  std::vector<IndexRow> out;
  for (const auto& r : read_tsv(kData + "/INDEX.tsv"))
    if (r.size() >= 10 && r[0].rfind("bh2009_", 0) == 0) out.push_back({r[0], r[1], r[6], r[8], r[9]});
  return out;
}

struct BallLabel {
  bool visible = false;
  double cx = 0, cy = 0;  // preview pixels (320x240): x in the 640-wide frame is 2 * cx
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool cut = false;
  // The ball is round: a box cut by the border keeps its full width across, so height / width
  // is the share of the ball in view.
  double in_view() const { return cut ? double(y1 - y0 + 1) / (x1 - x0 + 1) : 1.0; }
};

inline std::map<std::string, BallLabel> read_labels() {
  std::map<std::string, BallLabel> out;
  for (const auto& r : read_tsv(kData + "/labels-dev.tsv")) {
    if (r.size() < 9) continue;
    BallLabel l;
    l.visible = r[1] == "1";
    if (l.visible) {
      l.x0 = std::stoi(r[2]), l.y0 = std::stoi(r[3]), l.x1 = std::stoi(r[4]), l.y1 = std::stoi(r[5]);
      l.cx = std::stod(r[6]), l.cy = std::stod(r[7]);
    }
    l.cut = r[8] == "1";
    out[r[0]] = l;
  }
  return out;
}

inline std::string frame_path(const std::string& frame) { return kData + "/frames/" + frame + ".yuyv"; }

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
