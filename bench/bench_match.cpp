// A match in the simulator: four playing robots (two per team, the Game root each with its own
// engine, Perception on its own rendered camera) in one world. Reports simulated seconds per
// wall second; the target is at least 10x real time (issue 19).
#include <benchmark/benchmark.h>

#include <ctime>

#include "tools/runner/match_run.hpp"

namespace {
using namespace activa;

platform::Scenario four_robots() {
  auto s = platform::parse_scenario(R"(seed: 5
duration: 30
robots:
  - {name: red-1, team: red, x: -1.0, y: 0.6, theta: 0, head_pitch: 0.3}
  - {name: red-2, team: red, x: -2.0, y: -0.8, theta: 0.5, head_pitch: 0.3}
  - {name: blue-1, team: blue, x: 1.0, y: -0.6, theta: 3.14, head_pitch: 0.3}
  - {name: blue-2, team: blue, x: 2.0, y: 0.8, theta: -2.6, head_pitch: 0.3}
ball: {x: 0.2, y: 0.1}
)",
                                    ACTIVA_SOURCE_DIR "/bench/match.yaml");
  if (!s.ok()) throw std::runtime_error(s.message());
  return *s.value;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// realtime_factor: simulated seconds per wall second; cpu_realtime_factor: per CPU second (what
// it would be on a core of its own, on a machine shared with other work).
void BM_MatchRealtimeFactor(benchmark::State& state) {
  const platform::Scenario sc = four_robots();
  const double cpu0 = cpu_seconds();
  for (auto _ : state) {
    const tools::MatchRunResult r = tools::run_match(sc, tools::MatchRunOptions{});
    if (!r.ran) state.SkipWithError(to_text(r.diagnostics).c_str());
    benchmark::DoNotOptimize(r.sim_time);
  }
  state.counters["realtime_factor"] =
      benchmark::Counter(sc.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_realtime_factor"] = sc.duration * static_cast<double>(state.iterations()) / (cpu_seconds() - cpu0);
}
BENCHMARK(BM_MatchRealtimeFactor)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
