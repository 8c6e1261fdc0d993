// Turn (paper 5.2.1, Fig. 21): turns on the spot at a modulated fraction of the platform walk's
// maximum turn rate. Body activates it when v = 0 and w != 0.
#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

struct Turn : Component {
  // Body's rate, so a child it starts steps in the same cycles as Body modulates it.
  Turn() : Component(10.0) {}

  NumberIn speed = number_in("speed", 0, -1, 1, "left / counter-clockwise (+), right (-); fraction of max");

  void step(const Context& ctx) override { ctx.get<platform::Robot>().walk({0.0, 0.0, speed}); }
  // When Body hands over to GoStraight, GoStraight steps later in the same cycle and walks again.
  void on_stop(const Context& ctx) override { ctx.get<platform::Robot>().stop_walk(); }
};

ACTIVA_REGISTER_COMPONENT(Turn);

}  // namespace activa::primitives
