// Body (paper 5.2.1, Fig. 21): the robot's walk, modulated by a straight velocity v and a rotation
// velocity w in [-1, 1]. The walk cannot combine them, so Body runs exactly one of its children:
// GoStraight when v != 0 (v wins when both are set, as in the paper), else Turn when w != 0,
// else neither, and the walk stops.
#include <cmath>
#include <stdexcept>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

enum class Moving { Stopped, Straight, Turning };

struct Body : Component {
  Body() : Component(10.0) {}

  NumberIn v = number_in("v", 0, -1, 1, "straight: forward (+) / backward (-); has priority over w");
  NumberIn w = number_in("w", 0, -1, 1, "turn: left (+) / right (-); used only when v = 0");
  EnumOut<Moving> moving = enum_out<Moving>("moving", {"stopped", "straight", "turning"});

  // Children by name, like any holder; their `speed` is the modulation.
  Child<> straight = child("GoStraight", Role::Modulated);
  Child<> turn = child("Turn", Role::Modulated);

  // Below this a modulation counts as zero: an expression such as 0.4 * ball.x hovering around 0
  // would otherwise flip between walking and turning.
  static constexpr double kDeadband = 0.01;

  void on_start(const Context&) override {
    straight_speed_ = speed_of(straight);
    turn_speed_ = speed_of(turn);
    first_ = true;
  }

  void step(const Context& ctx) override {
    // Release before activate: the old child's on_stop stops the walk before the new one walks.
    if (std::abs(v) > kDeadband) {
      release(turn);
      straight_speed_.set(v);
      activate(straight);
      moving.set(Moving::Straight);
    } else if (std::abs(w) > kDeadband) {
      release(straight);
      turn_speed_.set(w);
      activate(turn);
      moving.set(Moving::Turning);
    } else {
      const bool was_stopped = moving == Moving::Stopped;
      release(straight);
      release(turn);
      if (first_ || !was_stopped) ctx.get<platform::Robot>().stop_walk();
      moving.set(Moving::Stopped);
    }
    first_ = false;
  }

  void on_stop(const Context&) override { moving.set(Moving::Stopped); }  // the children's on_stop stop the walk

 private:
  static NumberIn speed_of(const ChildRef& c) {
    Component& k = c.component();
    const int i = k.input_index("speed");
    if (i < 0) throw std::logic_error("Body: child '" + k.name() + "' has no input 'speed'");
    return NumberIn(&k, i);
  }

  NumberIn straight_speed_, turn_speed_;
  bool first_ = true;
};

ACTIVA_REGISTER_COMPONENT(Body);

}  // namespace activa::primitives
