// The team message on the wire (platform/gamecontroller/team_message.hpp): its layout, that what
// is written parses back the same, and that a robot drops, and counts, every datagram that is not
// a sane message of its own team.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "platform/gamecontroller/team_message.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;

gc::TeamMessage sample() {
  gc::TeamMessage m;
  m.team_number = 7;
  m.player_number = 3;
  m.fallen = false;
  m.pose_valid = true;
  m.ball_seen = true;
  m.chasing = true;
  m.sequence = 0x1234;
  m.pose = {-1500.0f, 250.5f, 1.25f};
  m.ball_age = 0.4f;
  m.ball = {800.0f, -120.0f};
  m.ball_cost = 6.5f;
  return m;
}

float f32_at(const gc::TeamMessageBytes& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
  float f;
  std::memcpy(&f, &v, 4);
  return f;
}

TEST(TeamMessage, FitsTheLeaguesLimitAndHasTheDocumentedLayout) {
  const gc::TeamMessageBytes b = gc::write_team_message(sample());
  EXPECT_LE(b.size(), gc::kTeamMessageLimit);
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "ACTt");
  EXPECT_EQ(b[4], 1);
  EXPECT_EQ(b[5], 7);
  EXPECT_EQ(b[6], 3);
  EXPECT_EQ(b[7], 2 | 4 | 8) << "pose valid, ball seen, chasing";
  EXPECT_EQ(b[8], 0x34);  // little-endian
  EXPECT_EQ(b[9], 0x12);
  EXPECT_EQ(f32_at(b, 10), -1500.0f);
  EXPECT_EQ(f32_at(b, 18), 1.25f);
  EXPECT_EQ(f32_at(b, 22), 0.4f);
  EXPECT_EQ(f32_at(b, 26), 800.0f);
  EXPECT_EQ(f32_at(b, 34), 6.5f);
  EXPECT_EQ(gc::team_port(7), 10007);
}

TEST(TeamMessage, WhatIsWrittenParsesBackTheSame) {
  gc::TeamMessage m = sample();
  EXPECT_EQ(gc::parse_team_message(gc::write_team_message(m)), m);
  m.fallen = true;
  m.chasing = false;
  m.ball_seen = false;
  m.ball_age = -1;
  EXPECT_EQ(gc::parse_team_message(gc::write_team_message(m)), m);
}

TEST(TeamMessage, EveryMalformedOrForeignDatagramIsCountedAndDropped) {
  const gc::TeamMessageBytes good = gc::write_team_message(sample());
  auto with = [&](std::size_t at, std::uint8_t v) {
    std::vector<std::uint8_t> b(good.begin(), good.end());
    b[at] = v;
    return b;
  };
  auto with_f32 = [&](std::size_t at, float f) {
    std::vector<std::uint8_t> b(good.begin(), good.end());
    std::uint32_t v;
    std::memcpy(&v, &f, 4);
    for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
    return b;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  struct Case {
    const char* what;
    std::vector<std::uint8_t> bytes;
    gc::Rejection why;
  };
  const std::vector<Case> cases = {
      {"one byte short", std::vector<std::uint8_t>(good.begin(), good.end() - 1), gc::Rejection::WrongSize},
      {"one byte long", [&] { std::vector<std::uint8_t> b(good.begin(), good.end()); b.push_back(0); return b; }(),
       gc::Rejection::WrongSize},
      {"empty", {}, gc::Rejection::WrongSize},
      {"header", with(0, 'R'), gc::Rejection::WrongHeader},
      {"version", with(4, 2), gc::Rejection::WrongVersion},
      {"other team", with(5, 8), gc::Rejection::OtherTeams},
      {"player 0", with(6, 0), gc::Rejection::BadValue},
      {"player 21", with(6, 21), gc::Rejection::BadValue},
      {"undefined flag", with(7, 16), gc::Rejection::BadValue},
      {"NaN x", with_f32(10, nan), gc::Rejection::BadValue},
      {"infinite y", with_f32(14, inf), gc::Rejection::BadValue},
      {"x 30 m", with_f32(10, 30000.0f), gc::Rejection::BadValue},
      {"NaN theta", with_f32(18, nan), gc::Rejection::BadValue},
      {"ball age -2", with_f32(22, -2.0f), gc::Rejection::BadValue},
      {"NaN ball", with_f32(30, nan), gc::Rejection::BadValue},
      {"negative cost", with_f32(34, -1.0f), gc::Rejection::BadValue},
      {"NaN cost", with_f32(34, nan), gc::Rejection::BadValue},
  };
  gc::ReceiveCounts counts;
  for (const Case& c : cases) {
    const gc::ReceiveCounts before = counts;
    EXPECT_FALSE(gc::accept_team_message(c.bytes, 7, counts)) << c.what;
    gc::Rejection why = gc::Rejection::None;
    const auto parsed = gc::parse_team_message(c.bytes, &why);
    if (!parsed) {
      EXPECT_EQ(why, c.why) << c.what;
    }
    EXPECT_EQ(counts.ignored(), before.ignored() + 1) << c.what;
  }
  EXPECT_EQ(counts.accepted, 0u);
  EXPECT_EQ(counts.wrong_size, 3u);
  EXPECT_EQ(counts.other_teams, 1u);
  EXPECT_EQ(counts.bad_value, 11u);
  EXPECT_TRUE(gc::accept_team_message(good, 7, counts));
  EXPECT_EQ(counts.accepted, 1u);
}

}  // namespace
}  // namespace activa::test
