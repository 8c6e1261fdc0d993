// Perception speed (issue 5: one step on 640x480 <= 1 ms, table build <= 50 ms; issue 7: one
// real 640x240 frame <= 0.5 ms). Real frames are read from the shared dataset, never copied.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "primitives/vision/calibrate.hpp"
#include "platform/replay/frame_file.hpp"
#include "primitives/vision/vision.hpp"

namespace {

using namespace activa::perception;
namespace platform = activa::platform;

const std::string kSim = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml";
const std::string kLab = std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.yaml";
const std::string kFrames = std::string(ACTIVA_SOURCE_DIR) + "/../shared/datasets/nao-2009/frames/";

ColourCalibration calibration(const std::string& path) {
  auto c = load_calibration_file(path);
  return c ? *c.value : ColourCalibration{};
}

// A 640x480 sim-like frame: sky, carpet from row 150, a line, a goal, a ball, noise.
platform::Frame synthetic_frame() {
  std::vector<std::uint8_t> rgb(640 * 480 * 3);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 6);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      Rgb c{90, 90, 100};
      if (y >= 150) c = {30, 140, 50};
      if (y >= 300 && y < 306) c = {240, 240, 240};
      if ((x >= 100 && x < 110 && y >= 60 && y < 160) || (x >= 300 && x < 310 && y >= 60 && y < 158) ||
          (x >= 100 && x < 310 && y >= 60 && y < 68))
        c = {240, 220, 30};
      if ((x - 420) * (x - 420) + (y - 340) * (y - 340) < 22 * 22) c = {255, 120, 0};
      std::uint8_t* p = &rgb[(y * 640 + x) * 3];
      p[0] = clamp_byte(c.r + noise(rng));
      p[1] = clamp_byte(c.g + noise(rng));
      p[2] = clamp_byte(c.b + noise(rng));
    }
  return platform::rgb_to_frame(rgb.data(), 640, 480);
}

void BM_ColourTableBuild_Sim(benchmark::State& st) {
  const auto cal = calibration(kSim);
  ColourTable t;
  for (auto _ : st) benchmark::DoNotOptimize(t.build(cal));
}
BENCHMARK(BM_ColourTableBuild_Sim)->Unit(benchmark::kMillisecond);

void BM_ColourTableBuild_Lab(benchmark::State& st) {
  if (!std::filesystem::exists(kLab)) {
    st.SkipWithError("no calibration/nao2009_lab.yaml");
    return;
  }
  const auto cal = calibration(kLab);
  ColourTable t;
  for (auto _ : st) benchmark::DoNotOptimize(t.build(cal));
}
BENCHMARK(BM_ColourTableBuild_Lab)->Unit(benchmark::kMillisecond);

void BM_BallDetection_640x480(benchmark::State& st) {
  Vision v;
  v.set_calibration(calibration(kSim));
  const auto img = synthetic_frame();
  const auto stim = static_cast<Stimulus>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(v.process(img.yuyv.data(), img.yuyv.size(), 640, 480, stim).ball.visible);
  st.SetLabel(v.detections().ball.visible ? "ball found" : "NO BALL");
}
BENCHMARK(BM_BallDetection_640x480)
    ->Arg(static_cast<int>(Stimulus::Ball))
    ->Arg(static_cast<int>(Stimulus::Everything))
    ->Arg(static_cast<int>(Stimulus::AnyBall))
    ->Unit(benchmark::kMicrosecond);

void BM_RealFrame_640x240(benchmark::State& st) {
  const auto img = platform::read_frame_file(kFrames + "bh2009_img000.yuyv", 640, 240);
  if (!img || !std::filesystem::exists(kLab)) {
    st.SkipWithError(("needs ../shared/datasets/nao-2009 and calibration/nao2009_lab.yaml: " + img.message()).c_str());
    return;
  }
  Vision v;
  v.set_calibration(calibration(kLab));
  const auto stim = static_cast<Stimulus>(st.range(0));
  for (auto _ : st) benchmark::DoNotOptimize(v.process(img->yuyv.data(), img->yuyv.size(), 640, 240, stim).ball.visible);
  st.SetLabel(v.detections().ball.visible ? "ball found" : "NO BALL");
}
BENCHMARK(BM_RealFrame_640x240)
    ->Arg(static_cast<int>(Stimulus::Ball))
    ->Arg(static_cast<int>(Stimulus::Everything))
    ->Unit(benchmark::kMicrosecond);

// Issue 7: `calibrate` on the dev split in <= 2 s (annotations -> samples -> table -> report).
void BM_CalibrateFromAnnotations_Dev(benchmark::State& st) {
  const std::string ann =
      std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/nao2009_lab.annotations.yaml";
  if (!std::filesystem::exists(kFrames)) {
    st.SkipWithError("needs ../shared/datasets/nao-2009");
    return;
  }
  for (auto _ : st) {
    auto rep = calibrate_from_annotations(ann, "");
    if (!rep) {
      st.SkipWithError("calibration failed");
      return;
    }
    benchmark::DoNotOptimize(rep.value->table.contested_total);
  }
}
BENCHMARK(BM_CalibrateFromAnnotations_Dev)->Unit(benchmark::kMillisecond);

}  // namespace
