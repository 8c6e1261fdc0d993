// The forward player's think part (issue 17): what all the YAML state machines cost per 30 Hz
// cycle of play (a camera frame's worth of decisions), in the simulator's closed loop from a
// copy of behaviors/. The engine's own per-body cost clock measures the machines' steps, so the
// simulator, the perception and the other primitives are not counted.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <ctime>

#include "engine/core/engine.hpp"
#include "engine/language/fsm_component.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"
#include "tools/runner/engine_host.hpp"

namespace {

using namespace activa;
namespace fs = std::filesystem;

// Nanoseconds the YAML machines' bodies took so far, by the engine's cost clock.
Nanos machines_cost(const Engine& engine, int& machines) {
  Nanos total = 0;
  machines = 0;
  for (const auto& c : engine.components())
    if (dynamic_cast<const FsmComponent*>(c.get())) {
      total += c->stats().total;
      ++machines;
    }
  return total;
}

// The engine's cost clock for this benchmark: CPU time of the thread, so a body preempted on a
// shared machine counts only what it ran (reading it costs a system call, ~0.1-0.3 us a body,
// the same for either build).
Nanos thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// One iteration is 1/30 s of play (the engine runs at 100 Hz, each machine at its own rate);
// its time is what the machines' bodies cost in it. The same seeded start every repetition, so
// every build plays the same game while its decisions are the same. Arg 1: expressions of the
// native subset run natively (issue 17), 0: all in Lua, as before.
void BM_PlayerThinkPer30HzCycle(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "activa-bench-think";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(ACTIVA_SOURCE_DIR "/behaviors", dir / "behaviors");
  {
    EngineOptions options{100.0};
    options.cost_clock = &thread_cpu;
    tools::EngineHost host{options};
    LuaSandbox::Limits limits;
    limits.native_expressions = state.range(0) != 0;
    if (has_errors(host.load_behaviors({(dir / "behaviors").string()}, limits))) state.SkipWithError("the behaviours did not load");
    auto sim = std::move(*platform::sim::Simulator::from_scenario(platform::random_start(3, 3600)).value);
    host.attach(sim->robot());
    host.start(*host.engine().find("Player"), 0);
    // 10 s of play first, untimed: the heap grows to its size there, so the page faults of a
    // fresh process (counted as the thread's CPU) fall outside the measured bodies.
    double sim_until = 10;
    while (sim->time() < sim_until) {
      host.cycle(seconds_to_nanos(sim->time()));
      sim->step(0.01);
    }
    int machines = 0;
    for (auto _ : state) {
      const Nanos before = machines_cost(host.engine(), machines);
      for (sim_until += 1.0 / 30; sim->time() < sim_until;) {
        host.cycle(seconds_to_nanos(sim->time()));
        sim->step(0.01);
      }
      state.SetIterationTime(static_cast<double>(machines_cost(host.engine(), machines) - before) * 1e-9);
    }
    state.counters["machines"] = machines;
    host.stop();
  }
  fs::remove_all(dir);
}
// 30 s of play a repetition (after the first 10): the approach, the search for the net, kicks.
BENCHMARK(BM_PlayerThinkPer30HzCycle)->ArgName("native")->Arg(1)->Arg(0)->UseManualTime()->Iterations(900)->Unit(benchmark::kMicrosecond);

}  // namespace
