#include "platform/sim/referee.hpp"

#include <algorithm>

#include "platform/sim/world.hpp"

namespace activa::platform::sim {

void Referee::officiate(World& world) {
  // Goals first: a ball in the net is also out, and a kick-off is what follows a goal.
  for (; goals_seen_ < world.goals().size(); ++goals_seen_)
    if (rules_.kickoff_after_goal) {
      world.place_ball({0, 0}, {0, 0});
      kickoffs_++;
    }
  const BallState& ball = world.ball();
  if (rules_.throw_in && ball.out && ball.vel.norm() < 0.01) {
    const FieldConfig& f = world.field();
    const double in_x = f.half_length() - 0.3;
    // Towards the own goal of the team that kicked it out: our robot's (-x) unless a playing
    // robot of the blue team, which attacks -x, touched it last (an obstacle does not count).
    const int by = world.last_touch();
    const bool blue = by >= 0 && world.bodies()[static_cast<std::size_t>(by)].pushable &&
                      world.bodies()[static_cast<std::size_t>(by)].team == Team::Blue;
    const double x = std::clamp(std::clamp(ball.pos.x(), -in_x, in_x) + (blue ? 1.0 : -1.0), -in_x, in_x);
    const double y = std::clamp(ball.pos.y(), -f.half_width() + 0.3, f.half_width() - 0.3);
    world.place_ball({x, y}, {0, 0});
    throw_ins_++;
    world.emit("throw_in", {{"x", x}, {"y", y}});
  }
}

}  // namespace activa::platform::sim
