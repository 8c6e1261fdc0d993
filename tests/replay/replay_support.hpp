// Shared by the replay tests: where the nao-2009 dataset is (it stays in the shared folder and is
// never copied into the repository), its index and labels, and the replay run `activa perceive`
// takes (tools/runner/replay_run.hpp), answering detections.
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

#include "primitives/vision/vision.hpp"
#include "tests/support/nao2009_dataset.hpp"
#include "tools/runner/replay_run.hpp"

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

// The replay run `activa perceive` takes, answering a frame's detections.
class PerceptionOnReplay {
 public:
  PerceptionOnReplay(std::vector<std::string> files, int width, int height, const std::string& calibration,
                     const char* stimulus = "everything")
      : run_(options(std::move(files), width, height, calibration, stimulus)) {
    run_.on_frame([this](const platform::Frame&, const perception::Vision& v) { last_ = v.detections(); });
  }

  // The next frame's detections, or nullopt (robot().error() says why) for a bad file.
  std::optional<perception::Detections> next() {
    if (run_.next() != tools::ReplayRun::Outcome::Processed) return std::nullopt;
    return last_;
  }
  double output(const char* name) const { return run_.output(name); }
  platform::ReplayRobot& robot() { return run_.robot(); }
  const std::vector<std::string>& errors() const { return run_.errors(); }

 private:
  static tools::ReplayRunOptions options(std::vector<std::string> files, int w, int h, const std::string& calibration,
                                         const char* stimulus) {
    tools::ReplayRunOptions o;
    o.frames.files = std::move(files);
    o.frames.width = w;
    o.frames.height = h;  // the camera: top, the camera of the log
    o.calibration = calibration;
    o.stimulus = stimulus;
    return o;
  }
  tools::ReplayRun run_;
  perception::Detections last_;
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
