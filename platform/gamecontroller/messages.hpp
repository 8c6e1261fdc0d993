// The SPL GameController's two wire messages (GameController3, RoboCupGameControlData.h): the
// control message it broadcasts about twice a second (RGme, version 18, 118 bytes) and the
// return message a robot answers with (RGrt, version 4, 32 bytes). Little-endian, no padding.
// Read and written field by field, so neither the host's struct layout nor its byte order
// matters. Field values are kept as sent (an unknown state stays 7), so writing what was parsed
// gives the same bytes back; what a value means is decided by whoever reads it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace activa::gamecontroller {

inline constexpr std::size_t kControlSize = 118;
inline constexpr std::uint8_t kControlVersion = 18;
inline constexpr std::size_t kReturnSize = 32;
inline constexpr std::uint8_t kReturnVersion = 4;
inline constexpr int kMaxPlayers = 20;
inline constexpr std::uint16_t kControlPort = 3838;
inline constexpr std::uint16_t kReturnPort = 3939;
inline constexpr std::uint8_t kNoTeam = 255;  // kickingTeam when none (or hidden)

enum class State : std::uint8_t { Initial = 0, Ready = 1, Set = 2, Playing = 3, Finished = 4, Standby = 5 };
enum class SetPlay : std::uint8_t {
  None = 0, GoalKick = 1, PushingFreeKick = 2, CornerKick = 3, KickIn = 4, PenaltyKick = 5
};
enum class GamePhase : std::uint8_t { Normal = 0, PenaltyShootout = 1, Overtime = 2, Timeout = 3 };
// Penalty codes of the SPL (12 and 13 are not used by the league).
enum class Penalty : std::uint8_t {
  None = 0, IllegalBallContact = 1, Pushing = 2, IllegalMotionInSet = 3, InactivePlayer = 4,
  IllegalPosition = 5, LeavingTheField = 6, RequestForPickup = 7, LocalGameStuck = 8,
  IllegalPositionInSet = 9, PlayerStance = 10, IllegalMotionInStandby = 11, Substitute = 14, Manual = 15
};

// Names as behaviours, scenario files and logs write them ("playing", "leaving_the_field").
const char* state_name(std::uint8_t state);      // "unknown" past standby
const char* penalty_name(std::uint8_t penalty);  // "other" for codes the league does not use
const char* set_play_name(std::uint8_t set_play);  // "unknown" past penalty_kick
std::optional<State> state_from_name(std::string_view name);
std::optional<Penalty> penalty_from_name(std::string_view name);

struct RobotInfo {
  std::uint8_t penalty = 0;  // a Penalty code
  std::uint8_t secs_till_unpenalised = 0;
  bool operator==(const RobotInfo&) const = default;
};

struct TeamInfo {
  std::uint8_t team_number = 0;
  std::uint8_t field_player_colour = 0;
  std::uint8_t goalkeeper_colour = 0;
  std::uint8_t goalkeeper = 0;  // player number, 1..20
  std::uint8_t score = 0;
  std::uint8_t penalty_shot = 0;
  std::uint16_t single_shots = 0;
  std::uint16_t message_budget = 0;
  std::array<RobotInfo, kMaxPlayers> players{};  // players[0] is player number 1
  bool operator==(const TeamInfo&) const = default;
};

struct ControlMessage {
  std::uint8_t packet_number = 0;
  std::uint8_t players_per_team = 0;
  std::uint8_t competition_phase = 0;
  std::uint8_t competition_type = 0;
  std::uint8_t game_phase = 0;  // a GamePhase
  std::uint8_t state = 0;       // a State
  std::uint8_t set_play = 0;    // a SetPlay
  std::uint8_t first_half = 1;
  std::uint8_t kicking_team = kNoTeam;
  std::int16_t secs_remaining = 0;
  std::int16_t secondary_time = 0;
  std::array<TeamInfo, 2> teams{};
  bool operator==(const ControlMessage&) const = default;

  // 0 or 1 if one of the teams has this number, else -1.
  int team_index(std::uint8_t team_number) const;
  // A player's penalty, or null if no team has that number or the player number is not 1..20.
  const RobotInfo* robot(std::uint8_t team_number, std::uint8_t player_number) const;
};

struct ReturnMessage {
  std::uint8_t player_number = 0;  // 1..20
  std::uint8_t team_number = 0;
  std::uint8_t fallen = 0;         // 1 fallen, 0 can play
  std::array<float, 3> pose{};     // x, y in mm (field centre, +x towards the opponent goal), theta in rad
  float ball_age = -1;             // s since the ball was last seen, -1 if never
  std::array<float, 2> ball{};     // relative to the robot, mm
  bool operator==(const ReturnMessage&) const = default;
};

// Why a datagram was ignored. Order matters only for printing.
enum class Rejection : std::uint8_t { None, WrongSize, WrongHeader, WrongVersion, OtherTeams, BadValue };
const char* to_string(Rejection r);

// Counts of what came in; never reset by the reader.
struct ReceiveCounts {
  std::uint64_t accepted = 0;
  std::uint64_t wrong_size = 0;
  std::uint64_t wrong_header = 0;
  std::uint64_t wrong_version = 0;
  std::uint64_t other_teams = 0;
  std::uint64_t bad_value = 0;
  void count(Rejection r);
  ReceiveCounts& operator+=(const ReceiveCounts& o);
  std::uint64_t ignored() const { return wrong_size + wrong_header + wrong_version + other_teams + bad_value; }
};

using ControlBytes = std::array<std::uint8_t, kControlSize>;
using ReturnBytes = std::array<std::uint8_t, kReturnSize>;

// Layout only: size, header, version. `why` (optional) says what was wrong.
std::optional<ControlMessage> parse_control(std::span<const std::uint8_t> bytes, Rejection* why = nullptr);
ControlBytes write_control(const ControlMessage& m);

// Layout only: size, header, version.
std::optional<ReturnMessage> parse_return(std::span<const std::uint8_t> bytes, Rejection* why = nullptr);
ReturnBytes write_return(const ReturnMessage& m);

// What a robot keeps: a well-formed control message of a game its team plays in, with a state,
// set play and game phase the league defines. Everything else is counted and dropped.
std::optional<ControlMessage> accept_control(std::span<const std::uint8_t> bytes, std::uint8_t our_team,
                                             ReceiveCounts& counts);

// What the GameController keeps (it checks the same): a well-formed return message with a player
// number 1..20, fallen 0 or 1, and no NaN.
std::optional<ReturnMessage> accept_return(std::span<const std::uint8_t> bytes, ReceiveCounts& counts);

}  // namespace activa::gamecontroller
