// An engine on a simulated clock with only the named registered primitives, serving a robot,
// and port access by name: the way YAML behaviours see the primitives.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::test {

struct Rig {
  SimClock clock;
  Engine engine{clock, EngineOptions{100.0}};
  std::vector<std::string> errors;  // from the engine's error path

  Rig(platform::Robot& robot, std::initializer_list<const char*> names) {
    for (const char* n : names)
      for (const auto& r : registered_components())
        if (r.name == n) engine.add(r.make());
    engine.provide<platform::Robot>(&robot);
    engine.on_error([this](const Component& c, const char* what) { errors.push_back(c.name() + ": " + what); });
  }

  Component& c(const char* name) {
    Component* k = engine.find(name);
    if (!k) throw std::logic_error(std::string("no component ") + name);
    return *k;
  }
  void in(const char* comp, const char* port, double v) {
    const int i = c(comp).input_index(port);
    ASSERT_GE(i, 0) << comp << "." << port;
    c(comp).set_input(i, v);
  }
  void choose(const char* comp, const char* port, const char* choice) {
    const int i = c(comp).input_index(port);
    ASSERT_GE(i, 0) << comp << "." << port;
    const int k = c(comp).inputs()[static_cast<std::size_t>(i)].choice_index(choice);
    ASSERT_GE(k, 0) << comp << "." << port << " = " << choice;
    c(comp).set_input(i, k);
  }
  double out(const char* comp, const char* port) {
    const int i = c(comp).output_index(port);
    EXPECT_GE(i, 0) << comp << "." << port;
    return i < 0 ? 0.0 : c(comp).output(i);
  }
  std::string out_choice(const char* comp, const char* port) {
    const int i = c(comp).output_index(port);
    EXPECT_GE(i, 0) << comp << "." << port;
    if (i < 0) return {};
    return c(comp).outputs()[static_cast<std::size_t>(i)].format(c(comp).output(i));
  }
  double t() const { return nanos_to_seconds(clock.now()); }
  // One base cycle at the current time, then time moves on by one base period.
  void cycle() {
    engine.cycle();
    clock.advance(engine.base_period());
  }
};

}  // namespace activa::test
