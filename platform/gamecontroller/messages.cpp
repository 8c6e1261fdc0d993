#include "platform/gamecontroller/messages.hpp"

#include <cmath>
#include <iterator>

#include "platform/gamecontroller/wire.hpp"

namespace activa::gamecontroller {
namespace {

using wire::Reader;
using wire::Writer;
using wire::framing;

constexpr char kControlHeader[4] = {'R', 'G', 'm', 'e'};
constexpr char kReturnHeader[4] = {'R', 'G', 'r', 't'};
constexpr std::size_t kTeamSize = 50;

TeamInfo read_team(Reader& r) {
  TeamInfo t;
  t.team_number = r.u8();
  t.field_player_colour = r.u8();
  t.goalkeeper_colour = r.u8();
  t.goalkeeper = r.u8();
  t.score = r.u8();
  t.penalty_shot = r.u8();
  t.single_shots = r.u16();
  t.message_budget = r.u16();
  for (auto& p : t.players) {
    p.penalty = r.u8();
    p.secs_till_unpenalised = r.u8();
  }
  return t;
}

void write_team(Writer& w, const TeamInfo& t) {
  w.u8(t.team_number);
  w.u8(t.field_player_colour);
  w.u8(t.goalkeeper_colour);
  w.u8(t.goalkeeper);
  w.u8(t.score);
  w.u8(t.penalty_shot);
  w.u16(t.single_shots);
  w.u16(t.message_budget);
  for (const auto& p : t.players) {
    w.u8(p.penalty);
    w.u8(p.secs_till_unpenalised);
  }
}

static_assert(18 + 2 * kTeamSize == kControlSize, "the control message is 18 bytes of game data and two teams");

constexpr const char* kStateNames[] = {"initial", "ready", "set", "playing", "finished", "standby"};
constexpr const char* kPenaltyNames[] = {"none", "illegal_ball_contact", "pushing", "illegal_motion_in_set",
                                         "inactive_player", "illegal_position", "leaving_the_field",
                                         "request_for_pickup", "local_game_stuck", "illegal_position_in_set",
                                         "player_stance", "illegal_motion_in_standby", nullptr, nullptr,
                                         "substitute", "manual"};

}  // namespace

const char* state_name(std::uint8_t state) { return state < std::size(kStateNames) ? kStateNames[state] : "unknown"; }

const char* set_play_name(std::uint8_t set_play) {
  static constexpr const char* kNames[] = {"none", "goal_kick", "pushing_free_kick", "corner_kick", "kick_in", "penalty_kick"};
  return set_play < std::size(kNames) ? kNames[set_play] : "unknown";
}

const char* penalty_name(std::uint8_t penalty) {
  return penalty < std::size(kPenaltyNames) && kPenaltyNames[penalty] ? kPenaltyNames[penalty] : "other";
}

std::optional<State> state_from_name(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kStateNames); ++i)
    if (name == kStateNames[i]) return static_cast<State>(i);
  return std::nullopt;
}

std::optional<Penalty> penalty_from_name(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kPenaltyNames); ++i)
    if (kPenaltyNames[i] && name == kPenaltyNames[i]) return static_cast<Penalty>(i);
  return std::nullopt;
}

const RobotInfo* ControlMessage::robot(std::uint8_t team_number, std::uint8_t player_number) const {
  const int t = team_index(team_number);
  if (t < 0 || player_number < 1 || player_number > kMaxPlayers) return nullptr;
  return &teams[static_cast<std::size_t>(t)].players[player_number - 1u];
}

int ControlMessage::team_index(std::uint8_t team_number) const {
  if (teams[0].team_number == team_number) return 0;
  if (teams[1].team_number == team_number) return 1;
  return -1;
}

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::None: return "accepted";
    case Rejection::WrongSize: return "wrong size";
    case Rejection::WrongHeader: return "wrong header";
    case Rejection::WrongVersion: return "wrong version";
    case Rejection::OtherTeams: return "other teams";
    case Rejection::BadValue: return "bad value";
  }
  return "?";
}

void ReceiveCounts::count(Rejection r) {
  switch (r) {
    case Rejection::None: ++accepted; break;
    case Rejection::WrongSize: ++wrong_size; break;
    case Rejection::WrongHeader: ++wrong_header; break;
    case Rejection::WrongVersion: ++wrong_version; break;
    case Rejection::OtherTeams: ++other_teams; break;
    case Rejection::BadValue: ++bad_value; break;
  }
}

ReceiveCounts& ReceiveCounts::operator+=(const ReceiveCounts& o) {
  accepted += o.accepted;
  wrong_size += o.wrong_size;
  wrong_header += o.wrong_header;
  wrong_version += o.wrong_version;
  other_teams += o.other_teams;
  bad_value += o.bad_value;
  return *this;
}

std::optional<ControlMessage> parse_control(std::span<const std::uint8_t> bytes, Rejection* why) {
  if (!framing(bytes, kControlSize, kControlHeader, kControlVersion, why)) return std::nullopt;
  Reader r{bytes.data() + 5};
  ControlMessage m;
  m.packet_number = r.u8();
  m.players_per_team = r.u8();
  m.competition_phase = r.u8();
  m.competition_type = r.u8();
  m.game_phase = r.u8();
  m.state = r.u8();
  m.set_play = r.u8();
  m.first_half = r.u8();
  m.kicking_team = r.u8();
  m.secs_remaining = r.i16();
  m.secondary_time = r.i16();
  for (auto& t : m.teams) t = read_team(r);
  return m;
}

ControlBytes write_control(const ControlMessage& m) {
  ControlBytes b{};
  Writer w{b.data()};
  w.bytes(kControlHeader, 4);
  w.u8(kControlVersion);
  w.u8(m.packet_number);
  w.u8(m.players_per_team);
  w.u8(m.competition_phase);
  w.u8(m.competition_type);
  w.u8(m.game_phase);
  w.u8(m.state);
  w.u8(m.set_play);
  w.u8(m.first_half);
  w.u8(m.kicking_team);
  w.i16(m.secs_remaining);
  w.i16(m.secondary_time);
  for (const auto& t : m.teams) write_team(w, t);
  return b;
}

std::optional<ReturnMessage> parse_return(std::span<const std::uint8_t> bytes, Rejection* why) {
  if (!framing(bytes, kReturnSize, kReturnHeader, kReturnVersion, why)) return std::nullopt;
  Reader r{bytes.data() + 5};
  ReturnMessage m;
  m.player_number = r.u8();
  m.team_number = r.u8();
  m.fallen = r.u8();
  for (auto& v : m.pose) v = r.f32();
  m.ball_age = r.f32();
  for (auto& v : m.ball) v = r.f32();
  return m;
}

ReturnBytes write_return(const ReturnMessage& m) {
  ReturnBytes b{};
  Writer w{b.data()};
  w.bytes(kReturnHeader, 4);
  w.u8(kReturnVersion);
  w.u8(m.player_number);
  w.u8(m.team_number);
  w.u8(m.fallen);
  for (float v : m.pose) w.f32(v);
  w.f32(m.ball_age);
  for (float v : m.ball) w.f32(v);
  return b;
}

std::optional<ControlMessage> accept_control(std::span<const std::uint8_t> bytes, std::uint8_t our_team,
                                             ReceiveCounts& counts) {
  Rejection why = Rejection::None;
  auto m = parse_control(bytes, &why);
  if (m && m->team_index(our_team) < 0) why = Rejection::OtherTeams;
  if (m && why == Rejection::None &&
      (m->state > static_cast<std::uint8_t>(State::Standby) || m->set_play > static_cast<std::uint8_t>(SetPlay::PenaltyKick) ||
       m->game_phase > static_cast<std::uint8_t>(GamePhase::Timeout)))
    why = Rejection::BadValue;
  counts.count(why);
  if (why != Rejection::None) return std::nullopt;
  return m;
}

std::optional<ReturnMessage> accept_return(std::span<const std::uint8_t> bytes, ReceiveCounts& counts) {
  Rejection why = Rejection::None;
  auto m = parse_return(bytes, &why);
  if (m && why == Rejection::None) {
    bool nan = std::isnan(m->ball_age);
    for (float v : m->pose) nan = nan || std::isnan(v);
    for (float v : m->ball) nan = nan || std::isnan(v);
    if (m->player_number < 1 || m->player_number > kMaxPlayers || m->fallen > 1 || nan) why = Rejection::BadValue;
  }
  counts.count(why);
  if (why != Rejection::None) return std::nullopt;
  return m;
}

}  // namespace activa::gamecontroller
