// The Manager's costs (issue 12): publishing the snapshot per cycle; the control loop's CPU
// per cycle with no client, one and fifty clients streaming at 10 Hz; an edited behaviour file
// from upload to applied in the loop. The forward player closed loop in the simulator, from a
// copy of behaviors/, its Manager on a free loopback port.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_library.hpp"
#include "tools/runner/engine_host.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager/manager_session.hpp"
// After Eigen: <resolv.h>, which httplib brings in, defines `_res`, a name Eigen uses.
#include <httplib.h>

namespace {

using namespace activa;
namespace fs = std::filesystem;

constexpr const char* kToken = "bench-token-0123456789abcdef";

Nanos thread_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanos>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The player closed loop through an engine host, with (or without) its Manager.
struct Host {
  fs::path dir;
  std::unique_ptr<platform::sim::Simulator> sim;  // outlives the host
  tools::EngineHost host{EngineOptions{100.0}};
  manager::ManagerSession* session = nullptr;  // the host's

  explicit Host(bool with_manager, const char* name) : dir(fs::temp_directory_path() / name) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(ACTIVA_SOURCE_DIR "/behaviors", dir / "behaviors");
    host.load_behaviors({(dir / "behaviors").string()});
    sim = std::move(*platform::sim::Simulator::from_scenario(platform::random_start(3, 3600)).value);
    host.attach(sim->robot());
    host.start(*host.engine().find("Player"), 0);
    if (with_manager) {
      manager::ManagerOptions m;
      m.listen.port = 0;
      m.token = kToken;
      std::string error, note;
      session = host.serve_manager(m, sim.get(), "sim", error, note);
    }
  }
  ~Host() {
    host.close_manager();
    host.stop();
    fs::remove_all(dir);
  }
  Engine& engine() { return host.engine(); }
  BehaviorLibrary& library() { return *host.library(); }
  // One cycle; returns the loop's CPU for it: the host's cycle with its hooks (the Manager's
  // boundary), not the simulator's step.
  Nanos cycle() {
    const Nanos t0 = thread_cpu();
    host.cycle(seconds_to_nanos(sim->time()));
    const Nanos cost = thread_cpu() - t0;
    sim->step(0.01);
    return cost;
  }
};

// Publishing the snapshot once a cycle, for the 13-component player (plus the example's
// ObstacleDetector: every registered component is in the engine).
void BM_ManagerPublishSnapshot(benchmark::State& state) {
  Host h(false, "activa-bench-publish");
  for (int i = 0; i < 300; ++i) h.cycle();  // into play: a tree of active components
  ManagerChannel channel;
  channel.publish(h.engine());  // the shape, once
  for (auto _ : state) channel.publish(h.engine());
  state.counters["components"] = static_cast<double>(h.engine().components().size());
}
BENCHMARK(BM_ManagerPublishSnapshot);

// The control loop paced at 100 Hz for 3 s of wall time while `clients` stream at 10 Hz
// (-1: no Manager at all). Reports the loop's CPU per cycle (mean and p99), the cycles that
// started more than a period late, and what the clients received.
void BM_ManagerLoopWithStreams(benchmark::State& state) {
  const int clients = static_cast<int>(state.range(0));
  Host h(clients >= 0, "activa-bench-streams");
  for (int i = 0; i < 100; ++i) h.cycle();
  std::atomic<bool> stop{false};
  std::atomic<long> messages{0};
  std::vector<std::thread> readers;
  for (int i = 0; i < std::max(clients, 0); ++i)
    readers.emplace_back([&, port = h.session->port()] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(5, 0);
      c.Get("/api/v1/stream?rate=10", {{"Authorization", std::string("Bearer ") + kToken}}, [&](const char* d, std::size_t n) {
        messages += static_cast<long>(std::count(d, d + n, '\n') / 2);  // "\n\n" ends each message
        return !stop.load();
      });
    });
  // Every client connected and receiving before measuring.
  while (messages.load() < clients) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::vector<double> costs;
  long missed = 0, received0 = messages.load();
  for (auto _ : state) {
    costs.clear();
    const auto period = std::chrono::milliseconds(10);
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < 300; ++i) {
      next += period;
      std::this_thread::sleep_until(next);
      if (std::chrono::steady_clock::now() - next > period) missed++;  // started a whole period late
      costs.push_back(static_cast<double>(h.cycle()) / 1e3);
    }
    std::sort(costs.begin(), costs.end());
    double sum = 0;
    for (double c : costs) sum += c;
    state.SetIterationTime(sum / static_cast<double>(costs.size()) / 1e6);  // mean CPU per cycle
    state.counters["p99_us"] = costs[costs.size() * 99 / 100];
    state.counters["median_us"] = costs[costs.size() / 2];
  }
  state.counters["missed_cycles"] = static_cast<double>(missed);
  state.counters["client_msgs_per_s"] =
      clients > 0 ? static_cast<double>(messages.load() - received0) / (3.0 * static_cast<double>(state.iterations())) : 0;
  stop = true;
  for (auto& t : readers) t.join();
}
BENCHMARK(BM_ManagerLoopWithStreams)
    ->Arg(-1)->Arg(0)->Arg(1)->Arg(50)->ArgName("clients")
    ->UseManualTime()->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

// An edited behaviour file from the upload (PUT over loopback) to applied in the loop, which
// runs freely on its own thread (as the simulator does); the answer arrives once the file is
// checked, saved and staged, and the loop swaps it in at its next cycle boundary. At 100 Hz a
// boundary comes every 10 ms, so there the wait for it adds up to one period.
void BM_ManagerUploadToApplied(benchmark::State& state) {
  Host h(true, "activa-bench-upload");
  std::atomic<bool> stop{false};
  std::thread loop([&] {
    while (!stop) h.cycle();
  });
  std::ifstream in(h.dir / "behaviors" / "follow_ball.yaml");
  const std::string original(std::istreambuf_iterator<char>(in), {});
  const manager::ManagerClient client({"127.0.0.1", h.session->port(), kToken});
  int n = 0;
  double answered_total = 0;
  for (auto _ : state) {
    std::string text = original;
    text.replace(text.find("default: 35"), 11, "default: " + std::to_string(30 + (n++ % 20)));
    const std::uint64_t g = h.library().generation();
    const auto t0 = std::chrono::steady_clock::now();
    const manager::Answer a = client.put("/api/v1/behaviors/follow_ball.yaml", text, "text/yaml");
    const auto t1 = std::chrono::steady_clock::now();
    if (a.status != 200) {
      state.SkipWithError(("upload refused: " + a.body).c_str());
      break;
    }
    while (h.library().generation() == g) std::this_thread::yield();
    const auto t2 = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(t2 - t0).count());
    answered_total += std::chrono::duration<double, std::milli>(t1 - t0).count();
  }
  state.counters["answer_ms"] = answered_total / static_cast<double>(std::max<std::int64_t>(state.iterations(), 1));
  stop = true;
  loop.join();
}
BENCHMARK(BM_ManagerUploadToApplied)->UseManualTime()->Iterations(30)->Repetitions(3)->Unit(benchmark::kMillisecond);

}  // namespace
