// A GameController for simulated games: runs a half as the league's does (initial, ready for
// 45 s, set, playing; ready again after a goal, with the kick-off for the team that conceded;
// finished when the half's clock runs out), sends real control messages over UDP about twice a
// second, and reads and checks the robots' return messages. Penalties count down and end on
// their own. It knows nothing of the simulator: whoever watches the world (the sim's referee)
// tells it about goals and players who left the field, and moves robots for penalties.
// Driven by the caller's clock (simulated time): step(now) never blocks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "platform/gamecontroller/messages.hpp"
#include "platform/gamecontroller/udp_socket.hpp"

namespace activa::gamecontroller {

struct GameControllerConfig {
  std::uint8_t our_team = 1;      // teams[0]: the robot under test plays here
  std::uint8_t their_team = 2;    // teams[1]
  std::uint8_t players_per_team = 7;
  double initial_s = 2.0;         // before the referee starts the half
  double ready_s = 45.0;
  double set_s = 5.0;
  double half_s = 600.0;          // the half's clock, which runs in playing only
  double kickoff_hold_s = 10.0;   // playing: the defenders wait this long (secondaryTime)
  double send_every_s = 0.5;
  bool we_kick_off = true;        // the first kick-off
  // The states follow the clock (the referee presses the buttons on time); off, only
  // next_state() and set_state() change them (a person at the Manager, say).
  bool automatic = true;
  Endpoint bind{0x7f000001, 0};   // return messages arrive here (127.0.0.1, a free port)
  Endpoint robots{0x7f000001, kControlPort};  // control messages go here
};

struct StateChange {
  double t = 0;
  State from = State::Initial, to = State::Initial;
};

struct ReceivedReturn {
  double t = 0;
  ReturnMessage message;
};

class GameController {
 public:
  explicit GameController(GameControllerConfig config);

  const GameControllerConfig& config() const { return config_; }
  // Binds the return port; an empty string or what went wrong.
  std::string open();
  Endpoint local() const { return socket_.local(); }
  void send_to(const Endpoint& robots) { config_.robots = robots; }

  // One step at `now` (seconds, never decreasing): advances the clocks and the states, sends a
  // control message when due, reads every return message waiting.
  void step(double now);
  // Stops sending (a GameController switched off); return messages are still read.
  void silence(bool off) { silent_ = off; }

  // The referee's buttons. Each takes effect at once and is sent with the next message.
  void goal(bool ours, double now);                  // playing only: score, then ready
  void penalise(std::uint8_t player, Penalty p, double secs, double now);  // a player of our team
  void unpenalise(std::uint8_t player);
  void next_state(double now);                      // initial -> ready -> set -> playing -> finished
  void set_state(State s, double now);
  // The referee's clock on or off: off, the states change only by the buttons above (a person
  // at the Manager runs the game); the half's clock and the penalties still count down.
  void set_automatic(bool on) { config_.automatic = on; }

  const ControlMessage& message() const { return msg_; }
  State state() const { return static_cast<State>(msg_.state); }
  bool penalised(std::uint8_t player) const;
  std::uint64_t packets_sent() const { return sent_; }

  // What happened, for the referee and the logs. Takers clear them.
  std::vector<StateChange> take_state_changes();
  std::vector<std::uint8_t> take_unpenalised();  // players whose penalty just ended (or was lifted)

  // Return messages: every one accepted, and the counts of accepted and dropped ones.
  const std::vector<ReceivedReturn>& returns() const { return returns_; }
  const ReceiveCounts& return_counts() const { return return_counts_; }

 private:
  void enter(State s, double now);
  void tick(double dt);
  void send();
  void receive(double now);

  GameControllerConfig config_;
  UdpSocket socket_;
  ControlMessage msg_;
  double now_ = 0;
  bool started_ = false;
  double state_since_ = 0;
  double half_left_ = 0;
  double next_send_ = 0;
  bool silent_ = false;
  bool we_kick_next_ = true;
  std::array<double, kMaxPlayers> penalty_left_{};
  std::uint64_t sent_ = 0;
  std::vector<StateChange> changes_;
  std::vector<std::uint8_t> unpenalised_;
  std::vector<ReceivedReturn> returns_;
  ReceiveCounts return_counts_;
};

}  // namespace activa::gamecontroller
