// The team message: what a robot tells its teammates, so that two of them do not chase the same
// ball and one that lost the ball can look where a teammate sees it. The league fixes only the
// transport (UDP broadcast on port 10000 + team number, at most 128 bytes, a message budget per
// game; ../shared/facts/gamecontroller.md); the content is the team's own. Ours is 38 bytes,
// little-endian, no padding, framed like the GameController's messages (header, version).
//
// | offset | size | field                                                                 |
// | 0      | 4    | header, ASCII "ACTt"                                                  |
// | 4      | 1    | version, 1                                                            |
// | 5      | 1    | team number                                                           |
// | 6      | 1    | player number, 1..20                                                  |
// | 7      | 1    | flags: 1 fallen, 2 pose valid, 4 ball seen, 8 chasing (other bits 0)  |
// | 8      | 2    | sequence, +1 per message of this sender, wraps                        |
// | 10     | 12   | pose: 3 x float32, x, y in mm (field centre, +x towards the opponent  |
// |        |      | goal, as the GameController's return message), theta in rad          |
// | 22     | 4    | ball age, float32 s since the sender last saw the ball, -1 if never   |
// | 26     | 8    | ball: 2 x float32, relative to the sender, mm                         |
// | 34     | 4    | ball cost, float32 s: the sender's estimate of its time to the ball   |
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "platform/gamecontroller/messages.hpp"

namespace activa::gamecontroller {

inline constexpr std::size_t kTeamMessageSize = 38;
inline constexpr std::size_t kTeamMessageLimit = 128;  // the league's limit on the payload
inline constexpr std::uint8_t kTeamMessageVersion = 1;
inline constexpr std::uint16_t kTeamPortBase = 10000;
static_assert(kTeamMessageSize <= kTeamMessageLimit);

// The port a team's messages use: 10000 + team number.
constexpr std::uint16_t team_port(std::uint8_t team_number) {
  return static_cast<std::uint16_t>(kTeamPortBase + team_number);
}

struct TeamMessage {
  std::uint8_t team_number = 0;
  std::uint8_t player_number = 0;  // 1..20
  bool fallen = false;
  bool pose_valid = false;
  bool ball_seen = false;  // ball_age and ball mean something
  bool chasing = false;    // the sender goes for the ball
  std::uint16_t sequence = 0;
  std::array<float, 3> pose{};  // mm, mm, rad
  float ball_age = -1;          // s
  std::array<float, 2> ball{};  // relative to the sender, mm
  float ball_cost = 0;          // s
  bool operator==(const TeamMessage&) const = default;
};

using TeamMessageBytes = std::array<std::uint8_t, kTeamMessageSize>;

// Layout: size, header, version, and no flag bit the table does not define (it could not be
// written back).
std::optional<TeamMessage> parse_team_message(std::span<const std::uint8_t> bytes, Rejection* why = nullptr);
TeamMessageBytes write_team_message(const TeamMessage& m);

// What a robot keeps: a well-formed message of its own team, player number 1..20, only defined
// flags, finite values within the carpet's reach (|x|, |y|, |ball| <= 20 m), a ball age >= -1
// and a cost >= 0. Everything else is counted and dropped. (A robot's own broadcasts come back
// to it; telling those apart is the link's job, which knows its player number.)
std::optional<TeamMessage> accept_team_message(std::span<const std::uint8_t> bytes, std::uint8_t our_team,
                                               ReceiveCounts& counts);

}  // namespace activa::gamecontroller
