// Simulator speed: one camera frame (render + YUYV packing), and a whole simulated match.
#include <benchmark/benchmark.h>

#include <cmath>

#include "platform/sim/sim_params.hpp"
#include "platform/sim/simulator.hpp"

namespace {
using namespace activa::platform;

SimSetup setup() {
  auto s = load_default_sim_setup();
  if (!s.ok()) throw std::runtime_error(s.message());
  return *s.value;
}

// A typical view: the top camera looking over the field at a goal, a robot and the ball in view.
// Arg 0: every camera_realism effect of the sim config on, the head still; 1: the same while the
// head turns at 2 rad/s (motion blur); 2: every effect off (the flat renderer).
void BM_RenderFrame(benchmark::State& state) {
  SimSetup s = setup();
  if (state.range(0) == 2) s.sim.realism.on.fill(false);
  sim::Simulator sim(s, 1);
  sim.robot().set_pose(Eigen::Vector3d(0.5, 0.2, 0.1));
  sim.add_robot(Eigen::Vector3d(2.0, 0.4, 3.0), sim::Team::Blue);
  sim.world().place_ball(Eigen::Vector2d(1.5, 0.1), Eigen::Vector2d::Zero());
  sim.robot().set_head_angles(0.0, 0.15);
  sim::SimRobot& r = sim.robot();
  const Eigen::Isometry3d cam = r.world_T_camera(CameraId::Top);
  const CameraIntrinsics in = r.intrinsics(CameraId::Top);
  Frame frame;
  frame.camera = CameraId::Top;
  frame.stamp = 1.0;
  r.set_head_angles(-2.0 / 30, 0.15);
  const Eigen::Isometry3d before = r.world_T_camera(CameraId::Top);
  for (auto _ : state) {
    if (state.range(0) == 1) r.renderer().set_previous_camera(CameraId::Top, before, frame.stamp - 1 / 30.0);
    r.renderer().render(cam, in, sim.world().ball().pos, sim.world().bodies(), 0, frame);
    benchmark::DoNotOptimize(frame.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// What changed camera settings add to a 640x480 frame (platform/sim/camera_effect.hpp): every
// setting off its default, so every step of the pass runs (the defaults cost nothing).
void BM_CameraEffect(benchmark::State& state) {
  sim::Simulator sim(setup(), 1);
  sim::SimRobot& r = sim.robot();
  Frame rendered;
  r.renderer().render(r.world_T_camera(CameraId::Top), r.intrinsics(CameraId::Top), sim.world().ball().pos,
                      sim.world().bodies(), 0, rendered);
  CameraSettings s;
  s.exposure = 80;
  s.gain = 40;
  s.hue = 10;
  s.saturation = 140;
  s.contrast = 36;
  s.brightness = 60;
  s.white_balance = 4500;
  sim::CameraEffect effect;
  effect.set(s);
  Frame frame = rendered;
  for (auto _ : state) {
    frame.yuyv = rendered.yuyv;  // the same input every time (copy: ~0.03 ms of it)
    effect.apply(frame);
    benchmark::DoNotOptimize(frame.yuyv.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CameraEffect)->Unit(benchmark::kMillisecond);

// 120 s of simulated time: physics at 200 Hz (physics_dt), frames at 30 fps, a controller at
// 100 Hz walking, turning the head and switching cameras. Reports sim seconds per wall second.
void BM_SimRealtimeFactor(benchmark::State& state) {
  const double duration = 120.0, cycle = 0.01;
  for (auto _ : state) {
    sim::Simulator sim(setup(), 1);
    sim.robot().set_pose(Eigen::Vector3d(-2.0, 0.0, 0.0));
    sim.world().place_ball(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, 0.1));
    sim.add_robot(Eigen::Vector3d(1.5, -0.5, 3.0), sim::Team::Blue);
    const int n = static_cast<int>(duration / cycle);
    std::uint64_t frames = 0;
    for (int i = 0; i < n; ++i) {
      const double t = i * cycle;
      sim.robot().walk(WalkCommand{1.0, 0.0, 0.3 * std::sin(t * 0.2)});
      sim.robot().set_head_target(std::sin(t), 0.3);
      if (i % 500 == 0) sim.robot().select_camera(i % 1000 ? CameraId::Top : CameraId::Bottom);
      sim.step(cycle);
      if (const Frame* f = sim.robot().latest_frame()) frames = f->seq;
    }
    benchmark::DoNotOptimize(frames);
    state.counters["frames"] = static_cast<double>(frames);
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimRealtimeFactor)->Unit(benchmark::kMillisecond);

}  // namespace
