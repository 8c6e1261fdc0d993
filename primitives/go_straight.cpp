// GoStraight (paper 5.2.1, Fig. 21): walks straight at a modulated fraction of the platform
// walk's maximum speed. Body activates it when v != 0; it may also be used on its own.
#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

struct GoStraight : Component {
  // Body's rate, so a child it starts steps in the same cycles as Body modulates it.
  GoStraight() : Component(10.0) {}

  NumberIn speed = number_in("speed", 0, -1, 1, "forward (+) / backward (-), fraction of the walk's max speed");
  NumberIn sideways = number_in("sideways", 0, -1, 1, "left (+) / right (-) at the same time, fraction of max");

  // Re-sent every step: the walk engine keeps the last command, and a modulation takes effect
  // at the next step without any bookkeeping here.
  void step(const Context& ctx) override { ctx.get<platform::Robot>().walk({speed, sideways, 0.0}); }
  // When Body hands over to Turn, Turn steps later in the same cycle and walks again.
  void on_stop(const Context& ctx) override { ctx.get<platform::Robot>().stop_walk(); }
};

ACTIVA_REGISTER_COMPONENT(GoStraight);

}  // namespace activa::primitives
