// The GameController side of a run. The robot's link (platform/gamecontroller) is the engine's
// service that GameState reads; where its control messages come from depends on the mode:
//   sim     the simulated GameController (platform/sim/sim_game) plays the scenario's game over
//           loopback UDP on ports the system picks, stepped before every engine cycle on
//           simulated time, with the robot's network side polled right after it (deterministic);
//   listen  a real GameController on the network: the link binds the player config's address
//           and port (0.0.0.0:3838) and runs on a thread of its own, on the wall clock; and the
//           team's messages (UDP broadcast on 10000 + team number), which the Team component
//           polls from the control loop.
#pragma once

#include <memory>
#include <string>

#include "engine/files/result.hpp"
#include "platform/gamecontroller/robot_link.hpp"
#include "platform/gamecontroller/team_link.hpp"
#include "platform/sim/game_script.hpp"
#include "platform/sim/sim_game.hpp"

namespace activa {
class Engine;
}
namespace activa::platform::sim {
class Simulator;
}

namespace activa::tools {

enum class GameMode { Sim, Listen };

class GameSession {
 public:
  // `player` is the robot's config (player and team number, address and ports); in sim mode the
  // address and ports are replaced by loopback ones.
  // Refused (a port cannot be bound, say) with one diagnostic naming the side that failed.
  static Result<std::unique_ptr<GameSession>> open(GameMode mode, const gamecontroller::LinkConfig& player,
                                                   const platform::GameScript& script = {});
  ~GameSession();

  GameMode mode() const { return mode_; }
  gamecontroller::RobotLink& link() { return *link_; }
  // The simulated GameController; null when listening.
  platform::sim::SimGame* game() { return game_.get(); }
  const platform::sim::SimGame* game() const { return game_.get(); }

  // Gives the engine the link and the simulated GameController (before the tree starts).
  void attach(Engine& engine);
  // Before every engine cycle: the simulated GameController, then the robot's network side.
  void before_cycle(platform::sim::Simulator& sim, platform::EventLog* log);
  // "GameController: ..." lines for the run's summary.
  std::string summary() const;

 private:
  GameSession() = default;
  GameMode mode_ = GameMode::Sim;
  std::unique_ptr<platform::sim::SimGame> game_;
  std::unique_ptr<gamecontroller::RobotLink> link_;
  std::unique_ptr<gamecontroller::TeamLink> team_;  // listening only
};

}  // namespace activa::tools
