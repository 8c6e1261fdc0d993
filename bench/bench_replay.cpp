// Issue 7 speed targets on the replay path: the Perception component, stepped by an Engine on a
// ReplayRobot, on one real 640x240 frame (<= 0.5 ms a frame), and `activa calibrate` on the dev
// split (annotations -> samples -> table -> file text, <= 2 s). The frames stay in the shared
// folder; without it the benchmarks skip.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "primitives/vision/calibrate.hpp"
#include "tools/runner/replay_run.hpp"

namespace {

using namespace activa;

const std::string kData = std::string(ACTIVA_SOURCE_DIR) + "/../shared/datasets/nao-2009";
const std::string kCal = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration";

// One engine cycle a frame (the replay run `activa perceive` takes); the frame is decoded once
// (cache) and re-delivered as a new image, so what is measured is the component's step: camera
// check, vision pipeline, publishing the ports.
void BM_Replay_PerceptionComponent_640x240(benchmark::State& st) {
  const std::string frame = kData + "/frames/bh2009_img000.yuyv";
  if (!std::filesystem::exists(frame)) {
    st.SkipWithError("needs ../shared/datasets/nao-2009");
    return;
  }
  tools::ReplayRunOptions o;
  o.frames.files = {frame};
  o.frames.width = 640;
  o.frames.height = 240;  // the camera: top, the camera of the log
  o.frames.loop = o.frames.cache = true;
  o.calibration = kCal + "/nao2009_lab.yaml";
  tools::ReplayRun replay(o);
  Component& p = replay.perception();
  p.set_input(p.input_index("stimulus"), static_cast<double>(st.range(0)));
  const int fresh = p.output_index("frame_fresh"), ball = p.output_index("ball_visible");
  std::int64_t misses = 0;
  for (auto _ : st) {
    replay.next();
    misses += p.output(fresh) == 0.0;
  }
  st.SetLabel(std::string(p.output(ball) != 0.0 ? "ball found" : "NO BALL") +
              (misses ? ", FRAMES NOT PROCESSED" : ""));
}
BENCHMARK(BM_Replay_PerceptionComponent_640x240)
    ->Arg(0)  // stimulus ball (what a player asks for)
    ->Arg(3)  // everything (activa perceive)
    ->Unit(benchmark::kMicrosecond);

void BM_Replay_Calibrate_Dev(benchmark::State& st) {
  if (!std::filesystem::exists(kData + "/frames")) {
    st.SkipWithError("needs ../shared/datasets/nao-2009");
    return;
  }
  for (auto _ : st) {
    auto rep = perception::calibrate_from_annotations(kCal + "/nao2009_lab.annotations.yaml", "");
    if (!rep) {
      st.SkipWithError("calibration failed");
      return;
    }
    benchmark::DoNotOptimize(perception::format_calibration_file(*rep.value).size());
  }
}
BENCHMARK(BM_Replay_Calibrate_Dev)->Unit(benchmark::kMillisecond);

}  // namespace
