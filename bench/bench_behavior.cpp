// Guard evaluation and hot-reload costs (issue 3).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <lua.hpp>

#include "engine/language/behavior_library.hpp"
#include "engine/core/engine.hpp"
#include "engine/language/fsm_component.hpp"
#include "engine/language/internal/lua_sandbox.hpp"
#include "engine/language/internal/native_expr.hpp"

namespace {

using namespace activa;

struct HeadLike : Component {
  HeadLike() : Component("HeadLike", 100) {}
  NumberOut pan = number_out("pan_deg");
  NumberOut tilt = number_out("tilt_deg");
  NumberIn v = number_in("pan_speed", 0, -1, 1);
  void step(const Context&) override {}
};

// A bare compiled two-term guard, for comparison with the anchor (40-90 ns).
void BM_LuaBareGuardCall(benchmark::State& state) {
  LuaSandbox lua;
  std::string err;
  lua_State* L = lua.state();
  lua_rawgeti(L, LUA_REGISTRYINDEX, lua.env_ref());
  lua_pushnumber(L, 12.0);
  lua_setfield(L, -2, "pan");
  lua_pop(L, 1);
  const int ref = lua.compile_expression("math.abs(pan) > 35 and pan < 90", "b.yaml", 1, err);
  for (auto _ : state) {
    lua.call(ref, err);
    benchmark::DoNotOptimize(lua_toboolean(L, -1));
    lua_pop(L, 1);
  }
}
BENCHMARK(BM_LuaBareGuardCall);

// The same guard natively (issue 17: <= 20 ns), reading a number output of another component.
void BM_NativeGuard(benchmark::State& state) {
  HeadLike head;
  NativeNames names;
  names.math = true;
  names.field = [](std::string_view name, std::string_view field, NativeLeaf& leaf) {
    if (name != "HeadLike" || field != "pan_deg") return false;
    leaf = {NativeLeaf::From::Output, 0, PortType::Number, {}};
    return true;
  };
  const auto guard = NativeExpr::compile("math.abs(HeadLike.pan_deg) > 35 and HeadLike.pan_deg < 90", names);
  if (!guard) state.SkipWithError("not in the native subset");
  const NativeSource source{&head, head.output_index("pan_deg")};
  NativeFrame frame;
  frame.outputs = &source;
  head.pan.set(12.0);
  for (auto _ : state) {
    NativeValue v;
    benchmark::DoNotOptimize(guard->eval(frame, v));
    benchmark::DoNotOptimize(v.truthy());
  }
}
BENCHMARK(BM_NativeGuard);

struct Files {
  std::filesystem::path dir;
  explicit Files(const char* name) : dir(std::filesystem::temp_directory_path() / name) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Files() { std::filesystem::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name, std::ios::trunc) << text;
  }
};

std::string follow(int threshold) {
  return "component: Follow\nrate_hz: 100\nparams:\n  turn_threshold_deg: {type: number, default: " +
         std::to_string(threshold) +
         ", min: 0, max: 90}\ninitial: Straight\nstates:\n  Straight:\n    activate: {HeadLike: {}}\n"
         "    transitions:\n      - {to: Turn, when: \"math.abs(HeadLike.pan_deg) > params.turn_threshold_deg\"}\n"
         "  Turn:\n    activate: {HeadLike: {}}\n    transitions:\n"
         "      - {to: Straight, when: \"math.abs(HeadLike.pan_deg) <= params.turn_threshold_deg\"}\n";
}

// One FSM step with one guard: binding the snapshot (an output, a param, state, state_time)
// plus evaluating a typical guard. Reported per evaluation. Arg 1: the guard runs natively
// (issue 17: <= 60 ns), 0: in Lua, as before.
void BM_FsmStepOneGuard(benchmark::State& state) {
  Files f("activa-bench-guard");
  f.write("follow.yaml", follow(35));
  SimClock clock;
  Engine engine(clock, EngineOptions{100.0, false});
  engine.add(std::make_unique<HeadLike>());
  LuaSandbox::Limits limits;
  limits.native_expressions = state.range(0) != 0;
  BehaviorLibrary lib(engine, {f.dir.string()}, limits);
  if (has_errors(lib.load())) state.SkipWithError("load failed");
  FsmComponent* fsm = lib.find("Follow");
  engine.activate(*fsm);
  engine.cycle();
  const Context ctx(engine, engine.services(), clock.now(), 0);
  if ((fsm->program().states[0].transitions[0].guard.native != nullptr) != limits.native_expressions)
    state.SkipWithError("the guard did not compile as asked");
  for (auto _ : state) fsm->step(ctx);
}
BENCHMARK(BM_FsmStepOneGuard)->ArgName("native")->Arg(1)->Arg(0);

// A set of behaviour files of the forward player's size, one of which is edited.
void write_set(const Files& f, int threshold) {
  f.write("follow.yaml", follow(threshold));
  for (int i = 0; i < 5; ++i) {
    std::string s = "component: Layer" + std::to_string(i) + "\nrate_hz: 10\ninitial: A\nstates:\n";
    for (int k = 0; k < 3; ++k)
      s += "  S" + std::to_string(k) + ":\n    activate: {" + (i == 0 ? std::string("Follow") : "Layer" + std::to_string(i - 1)) +
           ": {}}\n    transitions:\n      - {to: S" + std::to_string((k + 1) % 3) +
           ", when: \"state_time > 2 and HeadLike.pan_deg < 10\"}\n";
    s.replace(s.find("initial: A"), 10, "initial: S0");
    f.write("layer" + std::to_string(i) + ".yaml", s);
  }
}

// The set above loaded into an engine, the top layer active: what a reload replaces.
struct LoadedSet {
  Files files;
  SimClock clock;
  Engine engine{clock};
  std::unique_ptr<BehaviorLibrary> lib;
  int threshold = 30;
  LoadedSet(const char* dir, benchmark::State& state) : files(dir) {
    write_set(files, 35);
    engine.add(std::make_unique<HeadLike>());
    lib = std::make_unique<BehaviorLibrary>(engine, std::vector<std::string>{files.dir.string()});
    if (has_errors(lib->load())) state.SkipWithError("load failed");
    engine.activate(*lib->find("Layer4"));
    engine.cycle();
  }
  void edit() { files.write("follow.yaml", follow(threshold = threshold == 30 ? 40 : 30)); }
};

// End to end: read the folder, check the set, compile it (off the control loop).
void BM_ReloadOneEditedFile(benchmark::State& state) {
  LoadedSet s("activa-bench-reload", state);
  for (auto _ : state) {
    state.PauseTiming();
    s.edit();
    state.ResumeTiming();
    s.lib->reload();
    state.PauseTiming();
    s.lib->apply_pending();
    state.ResumeTiming();
  }
}
BENCHMARK(BM_ReloadOneEditedFile)->Unit(benchmark::kMicrosecond);

// Control-loop time at the swap: apply_pending() of a staged, checked set.
void BM_ReloadSwapOnControlLoop(benchmark::State& state) {
  LoadedSet s("activa-bench-swap", state);
  for (auto _ : state) {
    state.PauseTiming();
    s.edit();
    s.lib->reload();
    state.ResumeTiming();
    s.lib->apply_pending();
    s.engine.cycle();
  }
}
BENCHMARK(BM_ReloadSwapOnControlLoop)->Unit(benchmark::kMicrosecond);

long rss_kib() {
  std::ifstream s("/proc/self/statm");
  long pages = 0, resident = 0;
  s >> pages >> resident;
  return resident * 4;
}

// Memory over 10,000 reloads while the engine cycles.
void BM_TenThousandReloadsMemory(benchmark::State& state) {
  LoadedSet s("activa-bench-reload-mem", state);
  long after_warmup = 0, end = 0;
  for (auto _ : state) {
    for (int i = 0; i < 10000; ++i) {
      if (i == 500) after_warmup = rss_kib();
      s.edit();
      s.lib->reload();
      s.lib->apply_pending();
      s.engine.cycle();
      s.clock.advance(s.engine.base_period());
    }
    end = rss_kib();
  }
  state.counters["rss_growth_kib_after_500"] = static_cast<double>(end - after_warmup);
  state.counters["reloads_applied"] = static_cast<double>(s.lib->generation());
}
BENCHMARK(BM_TenThousandReloadsMemory)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
