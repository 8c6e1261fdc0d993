// Issue 14: the Manager's calibration session rebuilds the table after every stroke, off the
// control loop; table build from samples <= 5 ms, so the preview follows a stroke at once.
// A noisy 640x240 frame (sigma 6 per channel, as a real camera's) with ball, carpet, lines,
// goal and a red arm, 40 brush strokes over it; measured: one more stroke (brush pixels, the
// samples of all strokes summed, the table built) and the rebuild alone (undo/redo).
#include <benchmark/benchmark.h>

#include <random>

#include "primitives/vision/brush.hpp"
#include "tools/manager/calibration_session.hpp"

namespace {

using namespace activa;
using perception::ColourClass;

platform::Frame noisy_frame() {
  platform::Frame f;
  f.width = 640;
  f.height = 240;
  f.yuyv.resize(640 * 240 * 2);
  f.camera = platform::CameraId::Top;
  f.seq = 1;
  std::mt19937 rng(14);
  std::normal_distribution<double> noise(0, 6);
  const auto colour = [](int x, int y) -> perception::Yuv {
    if ((x - 320) * (x - 320) / 4 + (y - 150) * (y - 150) < 400) return {140, 80, 190};  // ball
    if (y < 60) return x > 200 && x < 440 ? perception::Yuv{150, 190, 90} : perception::Yuv{120, 128, 128};  // goal, wall
    if (y > 200 && x < 100) return {110, 100, 185};  // a red arm
    if (y % 60 < 4) return {220, 128, 128};          // lines
    return {100, 110, 100};                           // carpet
  };
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 640; x += 2) {
      const auto c = colour(x, y);
      std::uint8_t* p = &f.yuyv[(static_cast<std::size_t>(y) * 640 + x) * 2];
      p[0] = platform::clamp_byte(c.y + noise(rng));
      p[1] = platform::clamp_byte(c.u + noise(rng));
      p[2] = platform::clamp_byte(c.y + noise(rng));
      p[3] = platform::clamp_byte(c.v + noise(rng));
    }
  return f;
}

struct Session {
  manager::CalibrationSession s{"", nullptr};
  std::string frame;
  Session() {
    frame = *s.add_frame(noisy_frame()).value;
    const struct { ColourClass c; int x, y, r, grow; } strokes[] = {
        {ColourClass::Orange, 320, 150, 4, 20}, {ColourClass::Green, 100, 100, 12, 0}, {ColourClass::White, 300, 181, 1, 0},
        {ColourClass::Blue, 320, 30, 10, 0},    {ColourClass::None, 50, 220, 10, 0},   {ColourClass::None, 100, 30, 10, 0}};
    for (int i = 0; i < 40; ++i) {
      const auto& k = strokes[i % 6];
      (void)s.stroke(frame, k.c, {k.x + (i / 6) * 7, k.y, k.r, k.grow});
    }
  }
};

void BM_CalibrationStroke_TableBuild(benchmark::State& st) {
  Session ses;
  for (auto _ : st) {
    benchmark::DoNotOptimize(ses.s.stroke(ses.frame, ColourClass::Green, {400, 120, 8, 0}));
    st.PauseTiming();
    ses.s.undo();
    st.ResumeTiming();
  }
}
BENCHMARK(BM_CalibrationStroke_TableBuild)->Unit(benchmark::kMillisecond);

void BM_CalibrationRedo_TableBuild(benchmark::State& st) {
  Session ses;
  ses.s.undo();
  for (auto _ : st) {
    benchmark::DoNotOptimize(ses.s.redo());
    st.PauseTiming();
    ses.s.undo();
    st.ResumeTiming();
  }
}
BENCHMARK(BM_CalibrationRedo_TableBuild)->Unit(benchmark::kMillisecond);

void BM_CalibrationPreview(benchmark::State& st) {
  Session ses;
  for (auto _ : st) benchmark::DoNotOptimize(ses.s.preview(ses.frame));
}
BENCHMARK(BM_CalibrationPreview)->Unit(benchmark::kMillisecond);

}  // namespace
