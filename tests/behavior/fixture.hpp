// An engine with the test Sensor and Motor, and behaviour files in a temp folder.
#pragma once

#include <gtest/gtest.h>

#include "engine/language/behavior_events.hpp"
#include "engine/language/behavior_library.hpp"
#include "engine/core/engine.hpp"
#include "engine/language/fsm_component.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_components.hpp"

namespace activa::test {

struct BehaviorFixture : ::testing::Test {
  SimClock clock;
  Engine engine{clock, EngineOptions{100.0}};
  TempDir dir;
  Sensor* sensor = nullptr;
  Motor* motor = nullptr;
  std::unique_ptr<BehaviorLibrary> library;
  BehaviorEvents events;
  std::vector<std::string> transitions, reported;

  BehaviorFixture() {
    sensor = static_cast<Sensor*>(&engine.add(std::make_unique<Sensor>()));
    motor = static_cast<Motor*>(&engine.add(std::make_unique<Motor>()));
    events.on_transition = [this](const Component& c, const std::string& from, const std::string& to) {
      transitions.push_back(c.name() + ":" + from + "->" + to);
    };
    events.on_diagnostic = [this](const Diagnostic& d) { reported.push_back(d.str()); };
    engine.provide(&events);
  }

  // The sandboxes' clock stands still: a runaway guard is stopped by the instruction limit,
  // never by the wall-time limit a loaded test machine could reach first.
  static LuaSandbox::Limits frozen_lua_clock() {
    LuaSandbox::Limits l;
    l.clock = [] { return Nanos{0}; };
    return l;
  }

  // Loads the folder; fails the test on errors.
  void load() {
    library = std::make_unique<BehaviorLibrary>(engine, std::vector<std::string>{dir.path()}, frozen_lua_clock());
    const Diagnostics d = library->load();
    ASSERT_FALSE(has_errors(d)) << to_text(d);
  }
  FsmComponent& fsm(const std::string& name) {
    FsmComponent* f = library->find(name);
    EXPECT_NE(f, nullptr) << name;
    return *f;
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) {
      library->apply_pending();
      engine.cycle();
      clock.advance(engine.base_period());
    }
  }
};

}  // namespace activa::test
