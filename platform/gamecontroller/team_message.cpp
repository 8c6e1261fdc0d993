#include "platform/gamecontroller/team_message.hpp"

#include <cmath>

#include "platform/gamecontroller/wire.hpp"

namespace activa::gamecontroller {
namespace {

constexpr char kHeader[4] = {'A', 'C', 'T', 't'};
enum Flag : std::uint8_t { kFallen = 1, kPoseValid = 2, kBallSeen = 4, kChasing = 8 };
constexpr std::uint8_t kAllFlags = kFallen | kPoseValid | kBallSeen | kChasing;
constexpr float kReachMm = 20000;  // farther than any point of a field from any other

bool within(float v, float limit) { return std::isfinite(v) && std::abs(v) <= limit; }

}  // namespace

std::optional<TeamMessage> parse_team_message(std::span<const std::uint8_t> bytes, Rejection* why) {
  if (!wire::framing(bytes, kTeamMessageSize, kHeader, kTeamMessageVersion, why)) return std::nullopt;
  wire::Reader r{bytes.data() + 5};
  TeamMessage m;
  m.team_number = r.u8();
  m.player_number = r.u8();
  const std::uint8_t flags = r.u8();
  m.fallen = flags & kFallen;
  m.pose_valid = flags & kPoseValid;
  m.ball_seen = flags & kBallSeen;
  m.chasing = flags & kChasing;
  if (flags & ~kAllFlags) {  // kept out of the message, so a reader cannot hand it on unseen
    if (why) *why = Rejection::BadValue;
    return std::nullopt;
  }
  m.sequence = r.u16();
  for (auto& v : m.pose) v = r.f32();
  m.ball_age = r.f32();
  for (auto& v : m.ball) v = r.f32();
  m.ball_cost = r.f32();
  return m;
}

TeamMessageBytes write_team_message(const TeamMessage& m) {
  TeamMessageBytes b{};
  wire::Writer w{b.data()};
  w.bytes(kHeader, 4);
  w.u8(kTeamMessageVersion);
  w.u8(m.team_number);
  w.u8(m.player_number);
  w.u8(static_cast<std::uint8_t>((m.fallen ? kFallen : 0) | (m.pose_valid ? kPoseValid : 0) |
                                 (m.ball_seen ? kBallSeen : 0) | (m.chasing ? kChasing : 0)));
  w.u16(m.sequence);
  for (float v : m.pose) w.f32(v);
  w.f32(m.ball_age);
  for (float v : m.ball) w.f32(v);
  w.f32(m.ball_cost);
  return b;
}

std::optional<TeamMessage> accept_team_message(std::span<const std::uint8_t> bytes, std::uint8_t our_team,
                                               ReceiveCounts& counts) {
  Rejection why = Rejection::None;
  auto m = parse_team_message(bytes, &why);
  if (m && m->team_number != our_team) why = Rejection::OtherTeams;
  if (m && why == Rejection::None) {
    const bool ok = m->player_number >= 1 && m->player_number <= kMaxPlayers && within(m->pose[0], kReachMm) &&
                    within(m->pose[1], kReachMm) && within(m->pose[2], 100.0f) && std::isfinite(m->ball_age) &&
                    m->ball_age >= -1 && within(m->ball[0], kReachMm) && within(m->ball[1], kReachMm) &&
                    std::isfinite(m->ball_cost) && m->ball_cost >= 0;
    if (!ok) why = Rejection::BadValue;
  }
  counts.count(why);
  if (why != Rejection::None) return std::nullopt;
  return m;
}

}  // namespace activa::gamecontroller
