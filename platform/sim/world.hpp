// The simulated world: field, ball, robot bodies, sim time, and the events it produced.
// Ground truth lives here; it is for tests and logs, never for the Robot interface.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/field_config.hpp"
#include "platform/sim/field_geometry.hpp"

namespace activa::platform::sim {

struct BallState {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  bool off_carpet = false;  // hit the carpet's edge and stopped there
  bool out = false;         // outside the field lines
};

enum class Team : std::uint8_t { Red, Blue };

struct Body {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // x, y, theta in the world frame
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();   // world-frame vx, vy, omega
  double radius = 0.1;   // footprint circle for contacts
  double height = 0.57;  // box drawn by the camera renderer
  double width = 0.27;
  double depth = 0.2;
  Team team = Team::Red;
  bool fallen = false;
  // A playing robot among others: another robot walking into it moves it (an add_robot body is
  // an obstacle that stays put). The fastest push since its robot last looked, and where to.
  bool pushable = false;
  double pushed_speed = 0.0;
  Eigen::Vector2d pushed_dir = Eigen::Vector2d::Zero();
};

struct GoalEvent {
  double t = 0.0;
  GoalColour goal = GoalColour::Yellow;  // the goal the ball went into
  int side = 1;                          // +1: the plus_x goal
  int by = -1;                           // the body that touched the ball last, -1: none since placed
};

struct WorldEvent {
  double t = 0.0;
  std::string type;
  nlohmann::json fields;
};

class World {
 public:
  explicit World(const FieldConfig& field);

  double time() const { return time_; }
  const FieldGeometry& geometry() const { return geom_; }
  const FieldConfig& field() const { return geom_.cfg; }

  BallState& ball() { return ball_; }
  const BallState& ball() const { return ball_; }
  // Puts the ball somewhere (scenario, referee); re-arms goal counting.
  void place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel);

  std::vector<Body>& bodies() { return bodies_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  std::size_t add_body(const Body& b);
  // A robot's foot touched the ball (kicks); bodies the ball bounces off count too.
  void touch_ball(std::size_t body) { last_touch_ = static_cast<int>(body); }
  int last_touch() const { return last_touch_; }  // -1: none since the ball was placed

  const std::vector<GoalEvent>& goals() const { return goals_; }

  // Moves the ball by h seconds: rolling friction, bounces off posts, nets and bodies,
  // goal and out detection. Advances the clock.
  void step(double h);

  // Pushes body i out of other bodies and posts; returns the fastest approach speed of
  // the contacts resolved (0 if none), so a robot can decide whether it fell.
  double resolve_body_contacts(std::size_t i);

  void emit(const std::string& type, nlohmann::json fields);
  std::vector<WorldEvent> take_events();

 private:
  // True if the ball touched the circle.
  bool collide_circle(const Eigen::Vector2d& c, double radius, const Eigen::Vector2d& surface_vel, double restitution);
  void collide_segment(const Segment& s, double restitution);
  void check_goals_and_out();

  FieldGeometry geom_;
  BallState ball_;
  std::vector<Body> bodies_;
  std::vector<GoalEvent> goals_;
  std::vector<WorldEvent> events_;
  bool goal_latched_ = false;
  int last_touch_ = -1;
  double time_ = 0.0;
};

}  // namespace activa::platform::sim
