// The Manager's simulator controls (sim backend only): the world as it is, for a field view,
// and the commands a person gives it: place the ball or the robot, pause, resume, single-step,
// speed. Commands run on the control loop (posted through the channel); the truth is published
// by the loop after every cycle without waiting (try_lock).
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/core/published.hpp"
#include "platform/sim/simulator.hpp"

namespace activa::manager {

struct WorldTruth {
  double time = 0;
  bool paused = false;
  double speed = 0;  // times real time; 0: as fast as it goes
  platform::sim::BallState ball;
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();  // x, y, theta of our robot
  platform::sim::Stance stance = platform::sim::Stance::Upright;
  std::vector<platform::sim::Body> others;  // every other body (obstacles, robots)
  std::vector<platform::sim::GoalEvent> goals;
  platform::FieldConfig field;
};

class SimPanel {
 public:
  // On the loop thread; `speed` as the run starts (0: as fast as it goes).
  SimPanel(platform::sim::Simulator& sim, double speed);

  // ---- Control loop ----
  // Before a cycle: false while paused, so the host skips the cycle (a single step lets one
  // through).
  bool may_step();
  // At a cycle boundary (also while paused): publishes the truth, and says what happened since
  // the last one: say("goal", {t, side}), say("fall", {t}).
  void publish(const std::function<void(const char* type, const nlohmann::json& fields)>& say = {});
  // Sleeps so that simulated time keeps to the chosen speed (nothing at speed 0).
  void pace();
  // The commands, run by the loop.
  void place_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel);
  void place_robot(const Eigen::Vector3d& pose);
  void pause();
  void resume();
  void step(int cycles);
  void set_speed(double speed);

  // ---- Any thread ----
  WorldTruth truth() const;

  // After the loop stood still (at a breakpoint): the pace counts from now.
  void restart_pacing();

 private:

  platform::sim::Simulator& sim_;
  bool paused_ = false;
  int steps_ = 0;
  double speed_;
  std::chrono::steady_clock::time_point wall0_;
  double sim0_ = 0;
  std::size_t goals_told_ = 0;
  platform::sim::Stance stance_ = platform::sim::Stance::Upright;
  Published<WorldTruth> truth_;
};

}  // namespace activa::manager
