// Two small C++ components for behaviour tests: a Sensor whose outputs a test sets, and a
// Motor whose inputs a state machine modulates.
#pragma once

#include "engine/core/component.hpp"

namespace activa::test {

enum class Side { None, Left, Right };
enum class Mode { Slow, Fast };

struct Sensor : Component {
  Sensor() : Component("Sensor", 100) {}
  NumberOut x = number_out("x");
  BoolOut seen = bool_out("seen");
  EnumOut<Side> side = enum_out<Side>("side", {"none", "left", "right"});
  int starts = 0, stops = 0, steps = 0;
  void on_start(const Context&) override { ++starts; }
  void on_stop(const Context&) override { ++stops; }
  void step(const Context&) override { ++steps; }
};

struct Motor : Component {
  Motor() : Component("Motor", 100) {}
  NumberIn speed = number_in("speed", 0, -1, 1);
  BoolIn on = bool_in("on", false);
  EnumIn<Mode> mode = enum_in<Mode>("mode", {"slow", "fast"}, Mode::Slow);
  int starts = 0, stops = 0, steps = 0;
  void on_start(const Context&) override { ++starts; }
  void on_stop(const Context&) override { ++stops; }
  void step(const Context&) override { ++steps; }
};

}  // namespace activa::test
