// Inertial: whether the robot lies on the floor, and on which side, from the torso angles.
// The Player's Fallen transition reads it; it touches nothing.
#include <cmath>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/angles.hpp"
#include "platform/robot.hpp"

namespace activa {

struct Inertial : Component {
  Inertial() : Component(30.0) {}

  NumberIn fallen_deg = number_in("fallen_deg", 60, 10, 90, "torso tilt beyond which the robot is lying");
  BoolOut fallen = bool_out("fallen");
  BoolOut fallen_front = bool_out("fallen_front", "lying on its front (else on its back)");
  NumberOut pitch = number_out("torso_pitch_deg", "forward positive");
  NumberOut roll = number_out("torso_roll_deg");

  void step(const Context& ctx) override {
    const Eigen::Vector2d a = ctx.get<platform::Robot>().torso_angles() * platform::kDegreesPerRadian;
    roll.set(a.x());
    pitch.set(a.y());
    fallen.set(std::abs(a.y()) > fallen_deg || std::abs(a.x()) > fallen_deg);
    fallen_front.set(a.y() > 0);
  }
};

ACTIVA_REGISTER_COMPONENT(Inertial);

}  // namespace activa
