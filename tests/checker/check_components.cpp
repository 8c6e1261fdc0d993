// The checker tests' own C++ components, so the data files in tests/data/{good,bad} do not
// depend on which primitives happen to exist. Registered, so Catalogue::registered() has them.
#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"

namespace activa::test {
namespace {

enum class CheckMode { Slow, Fast };

struct CheckSensor : Component {
  CheckSensor() : Component(100) {}
  NumberOut x = number_out("x");
  BoolOut seen = bool_out("seen");
  void step(const Context&) override {}
};

struct CheckMotor : Component {
  CheckMotor() : Component(100) {}
  NumberIn speed = number_in("speed", 0, -1, 1);
  BoolIn on = bool_in("on", false);
  EnumIn<CheckMode> mode = enum_in<CheckMode>("mode", {"slow", "fast"}, CheckMode::Slow);
  void step(const Context&) override {}
};

ACTIVA_REGISTER_COMPONENT(CheckSensor);
ACTIVA_REGISTER_COMPONENT(CheckMotor);

}  // namespace
}  // namespace activa::test
