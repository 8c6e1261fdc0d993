// Orbit: walks sideways around a point ahead of the robot (the ball) while turning, so the robot
// keeps facing it: the walk's sideways and turn speeds at once, which Body, by the paper's
// design, never combines. The Player uses it to face the net before a front kick.
#include <cmath>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

struct Orbit : Component {
  Orbit() : Component(10.0) {}

  NumberIn direction = number_in("direction", 0, -1, 1, "+1 turns the robot left (walking right) around the point");
  NumberIn radius = number_in("radius_m", 0.25, 0.1, 1.0, "distance of the point ahead");

  void step(const Context& ctx) override {
    auto& robot = ctx.get<platform::Robot>();
    const platform::WalkLimits lim = robot.walk_limits();
    // Full sideways speed; the turn rate that keeps a point `radius` ahead in front: w = v / r.
    const double v = lim.max_sideways;
    const double w = lim.max_turn > 0 ? std::min(1.0, v / radius / lim.max_turn) : 0.0;
    robot.walk({0.0, -direction, direction * w});
  }
  void on_stop(const Context& ctx) override { ctx.get<platform::Robot>().stop_walk(); }
};

ACTIVA_REGISTER_COMPONENT(Orbit);

}  // namespace activa::primitives
