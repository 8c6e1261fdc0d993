// The Manager's view of the game (any backend whose engine has a GameController link): what the
// robot last heard from the GameController -- state, set play, kicking team, score, clocks and
// its team's penalties -- and, in a simulated game, the GameController's buttons for a person at
// the Manager: the referee's clock on or off, next state, a given state, penalise or unpenalise
// our robot, a goal. The buttons are refused while the referee's clock runs (it would undo them)
// and when the robot follows a real GameController (the person at its laptop has the buttons).
// Like the simulator's panel: commands run on the control loop; the view is published by the loop
// at each cycle boundary without waiting.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/core/published.hpp"
#include "platform/gamecontroller/robot_link.hpp"
#include "platform/sim/sim_game.hpp"

namespace activa::manager {

struct GameView {
  gamecontroller::LinkView link;  // what the robot heard, and the link's counts
  std::uint8_t team = 0, player = 0;
  bool simulated = false;  // a simulated GameController (sim_game below) runs the game
  bool automatic = false;  // its referee's clock moves the states on
  std::vector<platform::sim::GameRecord> records;  // the simulated game's, the last kRecords
  static constexpr std::size_t kRecords = 50;
};

class GamePanel {
 public:
  // On the loop thread. `game` is null when the robot follows a real GameController; `clock` is
  // the engine's (the backend's time), when the buttons are pressed.
  GamePanel(gamecontroller::RobotLink& link, platform::sim::SimGame* game, const Clock& clock);

  // ---- Control loop ----
  // At a cycle boundary: publishes the view, and says when the state or our penalty changed:
  // say("game", {state, penalty, secs_till_unpenalised}).
  void publish(const std::function<void(const char* type, const nlohmann::json& fields)>& say = {});
  platform::sim::SimGame* game() { return game_; }  // the buttons, for commands the loop runs
  double now() const { return nanos_to_seconds(clock_.now()); }

  // ---- Any thread ----
  GameView view() const;
  // Why a button cannot be pressed now, or empty (from the last published view).
  std::string refuses_buttons() const;

 private:
  gamecontroller::RobotLink& link_;
  platform::sim::SimGame* game_;
  const Clock& clock_;
  gamecontroller::LinkView heard_;  // the loop's last view of the link (kept when it is busy)
  std::uint8_t told_state_ = 0xff, told_penalty_ = 0xff;
  Published<GameView> view_;
};

// The view as the API sends it (docs/manager-api.md, GET /api/v1/game).
nlohmann::json game_json(const GameView& v);

}  // namespace activa::manager
