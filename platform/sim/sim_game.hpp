// A game in the simulator: the simulated GameController (platform/gamecontroller) and what the
// referees do around it. It plays the scenario's game script (scripted penalties, goals and
// button presses), tells the GameController about goals the world saw, penalises our robot for
// leaving the field, takes a penalised robot off the field and puts it back at the side line
// when the penalty ends, and places the ball on the centre spot for each kick-off (in SET); the
// simulator's referee throws the ball in only while playing. Runs before the robot's cycle, on
// simulated time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/event_log.hpp"
#include "platform/gamecontroller/game_controller.hpp"
#include "platform/sim/game_script.hpp"

namespace activa::platform::sim {

class Simulator;

struct GameRecord {
  double t = 0;
  std::string what;  // "state ready", "penalised pushing", "unpenalised", "goal theirs"
};

class SimGame {
 public:
  // `our_team` and `player` are the robot's (its player config); the GameController binds to
  // 127.0.0.1 on a free port.
  SimGame(const GameScript& script, std::uint8_t our_team, std::uint8_t player);

  // Binds the GameController's socket; an empty string or what went wrong.
  std::string open();
  // Where the robot's answers go (its link's return port) and where control messages go.
  gamecontroller::Endpoint return_endpoint() const { return controller_.local(); }
  void send_to(const gamecontroller::Endpoint& robot) { controller_.send_to(robot); }

  // Before the robot's cycle at sim.time(). log may be null.
  void step(Simulator& sim, EventLog* log);

  // The GameController's buttons, pressed by a person (the Manager) at simulated time `now`, and
  // noted in the records like the script's events; what follows (a robot taken off or put back,
  // the kick-off ball) happens at the next step(). With the referee's clock on, the clock moves
  // the states on by itself as well.
  void set_automatic(bool on, double now);
  bool automatic() const { return controller_.config().automatic; }
  void press_next_state(double now);
  void press_state(gamecontroller::State s, double now);
  void press_penalise(gamecontroller::Penalty p, double secs, double now);  // our robot
  void press_unpenalise(double now);
  void press_goal(bool ours, double now);  // counts only while playing
  std::uint8_t player() const { return player_; }

  gamecontroller::GameController& controller() { return controller_; }
  const gamecontroller::GameController& controller() const { return controller_; }
  const std::vector<GameRecord>& records() const { return records_; }
  bool removed() const { return removed_; }  // our robot is off the field, penalised
  double finished_at() const { return finished_at_; }  // when the half ended; -1 before

  // How far beyond a line the robot's centre may go before it has left the field (m).
  static constexpr double kLeaveMargin = 0.3;

 private:
  void note(double t, std::string what, EventLog* log);
  void remove(Simulator& sim);
  void put_back(Simulator& sim);

  GameScript script_;
  std::uint8_t player_;
  gamecontroller::GameController controller_;
  std::size_t next_event_ = 0;
  std::size_t goals_seen_ = 0;
  bool removed_ = false;
  double finished_at_ = -1;
  std::vector<GameRecord> records_;
};

}  // namespace activa::platform::sim
