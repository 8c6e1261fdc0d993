// The embedded simulator: one World, our SimRobot (body 0) and perhaps other playing robots
// (a scenario's `robots:`), scenario events, and logging.
// The caller drives time with step(dt); the physics runs in sub-steps of sim.physics_dt.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "platform/sim/sim_params.hpp"
#include "platform/event_log.hpp"
#include "platform/sim/referee.hpp"
#include "platform/sim/run_pictures.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/sim_robot.hpp"
#include "platform/sim/world.hpp"

namespace activa::platform::sim {

class Simulator {
 public:
  Simulator(const SimSetup& setup, std::uint64_t seed);
  // Loads the scenario's configs and sets up its start state and events.
  static Result<std::unique_ptr<Simulator>> from_scenario(const Scenario& scenario);
  // The default configs (platform/config), seed given.
  static Result<std::unique_ptr<Simulator>> with_defaults(std::uint64_t seed);

  World& world() { return world_; }
  const World& world() const { return world_; }
  SimRobot& robot() { return *robots_.front(); }
  // Every playing robot, robot 0 first; each has its own body, seed stream and cameras.
  SimRobot& robot(std::size_t i) { return *robots_.at(i); }
  std::size_t robot_count() const { return robots_.size(); }
  // Another playing robot (index returned); it and the others push each other.
  std::size_t add_player(const Eigen::Vector3d& pose, Team team, std::uint64_t seed);
  const SimSetup& setup() const { return setup_; }
  double time() const { return world_.time(); }
  // Off until given rules; it looks at the ball at the start of every step().
  Referee& referee() { return referee_; }
  const Referee& referee() const { return referee_; }

  void step(double dt);

  void schedule(const ScenarioEvent& e);  // applied when the sim time reaches e.t
  void apply(const ScenarioEvent& e);     // now
  std::size_t add_robot(const Eigen::Vector3d& pose, Team team);

  // Not owned; null to stop. The log gets the sim's events and a pose sample every
  // sim.pose_sample_period; the replay gets the same samples.
  void set_event_log(EventLog* log);
  void set_replay(Replay* replay) { replay_ = replay; }
  // Robot i's own log (not owned; null to stop): its pose samples and the events it caused.
  // While any robot has one, the main log samples only the ball.
  void set_robot_log(std::size_t i, EventLog* log);

 private:
  void sample();

  SimSetup setup_;
  World world_;
  std::vector<std::unique_ptr<SimRobot>> robots_;
  std::vector<EventLog*> robot_logs_;  // per robot, or empty
  Referee referee_;
  std::vector<ScenarioEvent> pending_;  // sorted by time
  std::size_t next_event_ = 0;
  EventLog* log_ = nullptr;
  Replay* replay_ = nullptr;
  double next_sample_ = 0.0;
};

}  // namespace activa::platform::sim
