// A robot's end of its team's messages: broadcasts our TeamMessage on port 10000 + team number,
// as often as the team's message budget allows, and keeps the last message of every teammate.
//
// One thread only, the control loop's: poll() never blocks (non-blocking UDP, one sendto at
// most), so the Team component calls it from its step and nothing needs a lock.
//
// Stepped hosts (the simulator, several robots in one process): whether a teammate's datagram
// has arrived when this robot's cycle reads would depend on the machine's load. With `stepped`,
// poll() only sends, and the host calls await() between cycles with the number of datagrams the
// team sent: every robot then reads in cycle k+1 exactly what its teammates sent up to cycle k.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "platform/gamecontroller/team_message.hpp"
#include "platform/gamecontroller/udp_socket.hpp"

namespace activa::gamecontroller {

inline constexpr int kGameMessageBudget = 1200;  // per team and game (plus 60 per extra minute)
inline constexpr double kGameSeconds = 1200;     // two halves of 10 min

struct TeamLinkConfig {
  std::uint8_t team_number = 0;
  std::uint8_t player_number = 1;
  // Where we listen; port 0 means team_port(team_number). Every robot of the team binds the same
  // port (address reuse), so a broadcast reaches them all, the sender included.
  Endpoint listen{0, 0};
  // Where our messages go: 255.255.255.255 on a robot's network; 127.255.255.255 reaches every
  // socket bound to the port on this machine (loopback: the simulator, the tests).
  std::uint32_t broadcast = 0xffffffffu;
  double min_interval_s = 0.5;  // never more often, whatever the budget
  double forget_after_s = 4.0;  // a teammate not heard for this long is not counted
  int team_players = 5;         // robots sharing the budget
  bool stepped = false;         // see above
};

// What the loop hands the link for our next message, and what is left of the budget when the
// GameController says so (its messageBudget and the game's time left); -1: unknown, the link
// then counts the team's messages itself against a 1200-message, 20-minute game.
struct TeamReport {
  TeamMessage message;  // team and player number and sequence are the link's
  int budget_left = -1;
  double seconds_left = -1;
};

struct Teammate {
  TeamMessage message;
  double heard_at = 0;  // the poll() time it was read
};

struct TeamView {
  std::array<std::optional<Teammate>, kMaxPlayers> mates;  // [player number - 1]; never our own
  ReceiveCounts counts;      // every datagram read, our own echoes included
  std::uint64_t echoes = 0;  // our own broadcasts, come back
  std::uint64_t sent = 0;
  std::uint64_t withheld = 0;  // messages not sent because the budget was spent
};

// Seconds between two of our messages so that what is left lasts the time left, the team's
// players sharing it evenly; at least `min_interval`; never (infinity) when nothing is left.
double send_interval(int budget_left, double seconds_left, int players, double min_interval);

class TeamLink {
 public:
  explicit TeamLink(TeamLinkConfig config);

  const TeamLinkConfig& config() const { return config_; }
  std::string open();  // binds the socket; empty, or what went wrong
  Endpoint local() const { return socket_.local(); }

  void report(const TeamReport& r) { report_ = r; }
  // Reads every waiting datagram (unless stepped), then sends our message if one is due. `now`:
  // seconds on a clock that only moves forward (the engine's).
  void poll(double now);
  const TeamView& view() const { return view_; }
  // Teammates heard within forget_after_s of `now`.
  int mates_heard(double now) const;

  // Stepped hosts, between cycles: reads until `total` datagrams (ours included) have been read
  // since open() or `timeout_s` passed, then whatever else is waiting; true if `total` was reached.
  bool await(std::uint64_t total, double now, double timeout_s);
  std::uint64_t datagrams() const { return view_.counts.accepted + view_.counts.ignored(); }

 private:
  void receive(double now);
  void send_if_due(double now);

  const TeamLinkConfig config_;
  UdpSocket socket_;
  TeamReport report_;
  TeamView view_;
  std::uint16_t sequence_ = 0;
  double next_send_ = 0;
  std::uint64_t team_messages_ = 0;  // ours sent and teammates' read: the count without a GameController
};

}  // namespace activa::gamecontroller
