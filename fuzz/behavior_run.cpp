// Fuzz target: a behaviour file that checks is run for a simulated second (100 cycles at
// 100 Hz) in an engine whose C++ components are stand-ins with the registered components'
// ports, their outputs drawn from the input. Guards, modulations and outputs run in the
// sandbox; whatever they do, the engine must keep cycling.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_check.hpp"
#include "engine/language/behavior_events.hpp"
#include "engine/language/fsm_component.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

using namespace activa;

// A registered component's ports without its body: its outputs change every step.
struct StandIn : Component {
  StandIn(const ComponentInfo& info, fuzz::Draws& draws) : Component(info.name, 100), draws_(draws) {
    for (const auto& p : info.inputs) declare_input(p);
    for (const auto& p : info.outputs) declare_output(p);
  }
  void step(const Context&) override {
    for (std::size_t i = 0; i < outputs().size(); ++i) {
      const PortSpec& p = outputs()[i];
      const std::uint64_t n = p.type == PortType::Enum ? std::max<std::size_t>(p.choices.size(), 1) : 2;  // or a bool
      const double v = p.type == PortType::Number ? draws_.number() : static_cast<double>(draws_.next() % n);
      set_output(static_cast<int>(i), v);
    }
  }
  fuzz::Draws& draws_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Catalogue& cat = Catalogue::registered();
  const CheckedSet set = check_behaviors({{"fuzz.yaml", fuzz::text_of(data, size)}}, cat);
  if (!set.ok() || set.programs.empty() || !set.programs.front()) return 0;
  fuzz::Draws draws(data, size);
  SimClock clock;
  Engine engine(clock, EngineOptions{100.0});
  BehaviorEvents events;
  events.on_diagnostic = [](const Diagnostic& d) { (void)d.str(); };  // failing guards: formatted, not printed
  engine.provide(&events);
  for (const auto& [name, info] : cat.all()) engine.add(std::make_unique<StandIn>(info, draws));
  auto& fsm = static_cast<FsmComponent&>(engine.add(std::make_unique<FsmComponent>(set.programs.front())));
  Diagnostics diags;
  if (!set.programs.front()->link(engine, diags)) __builtin_trap();  // a checked file always links
  engine.activate(fsm);
  for (int i = 0; i < 100; ++i) {
    engine.cycle();
    clock.advance(engine.base_period());
  }
  return 0;
}
