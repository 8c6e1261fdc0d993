// Perception's worst frame (issue 18: median <= 0.3 ms, max over a 120 s run <= 2 ms on 640x480).
// A 120 s seeded run of the simulator with every camera effect on (3600 frames: the head
// scanning, the body turning, other robots and the ball in view), Vision on each frame. Each
// frame is timed twice: on the wall clock (what the run's per-component statistics see) and on
// the thread's CPU clock (only our own work: a frame the scheduler preempted costs no CPU here).
// Counters: median and max of each, and the frame of the max.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "platform/sim/simulator.hpp"
#include "primitives/vision/vision.hpp"

namespace {
using namespace activa;

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

void BM_PerceptionWorstFrameOf120s(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    auto made = platform::sim::Simulator::with_defaults(5);
    if (!made) {
      state.SkipWithError(made.message().c_str());
      return;
    }
    platform::sim::Simulator& sim = **made.value;
    sim.add_robot(Eigen::Vector3d(1.0, 0.4, 3.0), platform::sim::Team::Blue);
    sim.add_robot(Eigen::Vector3d(1.8, -0.5, 2.5), platform::sim::Team::Red);
    sim.add_robot(Eigen::Vector3d(-0.5, 1.2, -1.0), platform::sim::Team::Blue);
    sim.world().place_ball(Eigen::Vector2d(1.2, 0.1), Eigen::Vector2d::Zero());
    perception::Vision vision;
    vision.load_calibration(std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml");
    std::vector<double> wall, cpu;
    wall.reserve(3600);
    cpu.reserve(3600);
    std::uint64_t seq = 0;
    std::size_t worst = 0, worst_cpu = 0;
    platform::Frame worst_frame;
    for (int i = 0; i < 12000; ++i) {  // 120 s in 10 ms steps
      const double t = i * 0.01;
      // The head scans +-1 rad at 0.25 Hz (up to 1.6 rad/s: blurred frames), the body turns slowly.
      sim.robot().set_pose(Eigen::Vector3d(-0.5, 0.0, 0.3 * std::sin(0.05 * t)));
      sim.robot().set_head_angles(std::sin(2 * M_PI * 0.25 * t), 0.15 + 0.25 * std::sin(2 * M_PI * 0.07 * t));
      sim.robot().select_camera(std::fmod(t, 10.0) < 5 ? platform::CameraId::Top : platform::CameraId::Bottom);
      sim.step(0.01);
      const platform::Frame* f = sim.robot().latest_frame();
      if (!f || f->seq == seq) continue;
      seq = f->seq;
      const double c0 = thread_cpu_us();
      const auto w0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(vision.process(*f, perception::Stimulus::Ball));
      const auto w1 = std::chrono::steady_clock::now();
      const double c1 = thread_cpu_us();
      wall.push_back(std::chrono::duration<double, std::micro>(w1 - w0).count());
      cpu.push_back(c1 - c0);
      if (wall.back() >= wall[worst]) worst = wall.size() - 1;
      if (cpu.back() >= cpu[worst_cpu]) {
        worst_cpu = cpu.size() - 1;
        worst_frame = *f;
      }
    }
    // The costliest frame again, 20 times: if its best is near the median, the peak was the
    // machine (preemption, a stolen slice, a page fault), not what the frame shows.
    double again = 1e18;
    for (int k = 0; k < 20; ++k) {
      const double c0 = thread_cpu_us();
      benchmark::DoNotOptimize(vision.process(worst_frame, perception::Stimulus::Ball));
      again = std::min(again, thread_cpu_us() - c0);
    }
    state.ResumeTiming();
    state.counters["worst_cpu_frame_again_us"] = again;
    auto median = [](std::vector<double> v) {
      std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
      return v[v.size() / 2];
    };
    state.counters["frames"] = static_cast<double>(wall.size());
    state.counters["wall_median_us"] = median(wall);
    state.counters["wall_max_us"] = *std::max_element(wall.begin(), wall.end());
    state.counters["cpu_median_us"] = median(cpu);
    state.counters["cpu_max_us"] = *std::max_element(cpu.begin(), cpu.end());
    state.counters["cpu_max_after_first_us"] = *std::max_element(cpu.begin() + 1, cpu.end());
    state.counters["first_frame_cpu_us"] = cpu.front();
    state.counters["worst_wall_frame"] = static_cast<double>(worst);
    state.counters["worst_cpu_frame"] = static_cast<double>(worst_cpu);
  }
}
BENCHMARK(BM_PerceptionWorstFrameOf120s)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
