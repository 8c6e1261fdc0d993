// The paper's first example of a component (section 4): is there an obstacle closer than D mm
// in front of the robot, on its left or on its right? Reads the two chest sonars.
#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/robot.hpp"

namespace activa::examples {

enum class Obstacle { None, Front, Left, Right };

struct ObstacleDetector : Component {
  ObstacleDetector() : Component(10.0) {}

  NumberIn distance = number_in("distance_mm", 400, 0, 2550, "report obstacles nearer than this");
  EnumOut<Obstacle> obstacle = enum_out<Obstacle>("obstacle", {"none", "front", "left", "right"});

  void step(const Context& ctx) override {
    const platform::Sonar s = ctx.get<platform::Robot>().sonar();
    const double d = distance / 1000.0;
    const bool left = s.left < d, right = s.right < d;
    obstacle.set(left && right ? Obstacle::Front : left ? Obstacle::Left : right ? Obstacle::Right : Obstacle::None);
  }
};

ACTIVA_REGISTER_COMPONENT(ObstacleDetector);

}  // namespace activa::examples
