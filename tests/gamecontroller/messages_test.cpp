// The GameController's wire messages against packets built by hand from the field table
// (../shared/facts/gamecontroller.md): every field a distinct value, multi-byte fields with
// distinct high and low bytes, so a swapped, shifted or misread field shows.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "platform/gamecontroller/messages.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;
using Bytes = std::vector<std::uint8_t>;

void put16(Bytes& b, std::size_t at, std::uint16_t v) {
  b[at] = static_cast<std::uint8_t>(v & 0xff);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put_float(Bytes& b, std::size_t at, std::uint32_t ieee) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(ieee >> (8 * i));
}

// A control message, byte by byte at the table's offsets. Team t's fields are offset by t so the
// two teams differ everywhere; player i's penalty is i % 16 and its time 100 + i (+ 50 for team 1).
Bytes control_packet() {
  Bytes b(118, 0);
  std::memcpy(b.data(), "RGme", 4);
  b[4] = 18;
  b[5] = 201;   // packetNumber
  b[6] = 7;     // playersPerTeam
  b[7] = 1;     // competitionPhase
  b[8] = 2;     // competitionType
  b[9] = 3;     // gamePhase: timeout
  b[10] = 5;    // state: standby
  b[11] = 4;    // setPlay: kick-in
  b[12] = 0;    // firstHalf: second half
  b[13] = 42;   // kickingTeam
  put16(b, 14, 0x0259);  // secsRemaining 601
  put16(b, 16, 0xfffd);  // secondaryTime -3
  for (std::size_t t = 0; t < 2; ++t) {
    const std::size_t o = 18 + 50 * t;
    b[o + 0] = static_cast<std::uint8_t>(17 + t);  // teamNumber
    b[o + 1] = static_cast<std::uint8_t>(6 + t);   // fieldPlayerColour
    b[o + 2] = static_cast<std::uint8_t>(8 + t);   // goalkeeperColour
    b[o + 3] = static_cast<std::uint8_t>(12 + t);  // goalkeeper
    b[o + 4] = static_cast<std::uint8_t>(9 + t);   // score
    b[o + 5] = static_cast<std::uint8_t>(3 + t);   // penaltyShot
    put16(b, o + 6, static_cast<std::uint16_t>(0x1234 + t));  // singleShots
    put16(b, o + 8, static_cast<std::uint16_t>(0x04b0 + t));  // messageBudget 1200
    for (std::size_t i = 0; i < 20; ++i) {
      b[o + 10 + 2 * i] = static_cast<std::uint8_t>(i % 16);
      b[o + 11 + 2 * i] = static_cast<std::uint8_t>(100 + i + 50 * t);
    }
  }
  return b;
}

Bytes return_packet() {
  Bytes b(32, 0);
  std::memcpy(b.data(), "RGrt", 4);
  b[4] = 4;
  b[5] = 3;    // playerNum
  b[6] = 17;   // teamNum
  b[7] = 1;    // fallen
  put_float(b, 8, 0x449a5000);   // x 1234.5 mm
  put_float(b, 12, 0xc4299000);  // y -678.25 mm
  put_float(b, 16, 0x3fc00000);  // theta 1.5 rad
  put_float(b, 20, 0x40300000);  // ballAge 2.75 s
  put_float(b, 24, 0x43964000);  // ball x 300.5 mm
  put_float(b, 28, 0xc3164000);  // ball y -150.25 mm
  return b;
}

TEST(ControlMessage, HandBuiltPacketParsesToEveryField) {
  const auto m = gc::parse_control(control_packet());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->packet_number, 201);
  EXPECT_EQ(m->players_per_team, 7);
  EXPECT_EQ(m->competition_phase, 1);
  EXPECT_EQ(m->competition_type, 2);
  EXPECT_EQ(m->game_phase, 3);
  EXPECT_EQ(m->state, 5);
  EXPECT_EQ(m->set_play, 4);
  EXPECT_EQ(m->first_half, 0);
  EXPECT_EQ(m->kicking_team, 42);
  EXPECT_EQ(m->secs_remaining, 601);
  EXPECT_EQ(m->secondary_time, -3);
  for (std::size_t t = 0; t < 2; ++t) {
    SCOPED_TRACE(t);
    const gc::TeamInfo& team = m->teams[t];
    EXPECT_EQ(team.team_number, 17 + t);
    EXPECT_EQ(team.field_player_colour, 6 + t);
    EXPECT_EQ(team.goalkeeper_colour, 8 + t);
    EXPECT_EQ(team.goalkeeper, 12 + t);
    EXPECT_EQ(team.score, 9 + t);
    EXPECT_EQ(team.penalty_shot, 3 + t);
    EXPECT_EQ(team.single_shots, 0x1234 + t);
    EXPECT_EQ(team.message_budget, 1200 + t);
    for (std::size_t i = 0; i < 20; ++i) {
      EXPECT_EQ(team.players[i].penalty, i % 16) << i;
      EXPECT_EQ(team.players[i].secs_till_unpenalised, 100 + i + 50 * t) << i;
    }
  }
  EXPECT_EQ(m->team_index(17), 0);
  EXPECT_EQ(m->team_index(18), 1);
  EXPECT_EQ(m->team_index(19), -1);
}

TEST(ControlMessage, WritingTheParsedMessageGivesTheSameBytes) {
  const Bytes b = control_packet();
  const gc::ControlBytes w = gc::write_control(*gc::parse_control(b));
  EXPECT_EQ(Bytes(w.begin(), w.end()), b);
}

TEST(ControlMessage, WriteThenParseIsIdentityForRandomMessages) {
  std::mt19937 rng(7);
  auto byte = [&] { return static_cast<std::uint8_t>(rng() & 0xff); };
  for (int n = 0; n < 500; ++n) {
    gc::ControlMessage m;
    m.packet_number = byte();
    m.players_per_team = byte();
    m.competition_phase = byte();
    m.competition_type = byte();
    m.game_phase = byte();
    m.state = byte();
    m.set_play = byte();
    m.first_half = byte();
    m.kicking_team = byte();
    m.secs_remaining = static_cast<std::int16_t>(rng());
    m.secondary_time = static_cast<std::int16_t>(rng());
    for (auto& t : m.teams) {
      t.team_number = byte();
      t.field_player_colour = byte();
      t.goalkeeper_colour = byte();
      t.goalkeeper = byte();
      t.score = byte();
      t.penalty_shot = byte();
      t.single_shots = static_cast<std::uint16_t>(rng());
      t.message_budget = static_cast<std::uint16_t>(rng());
      for (auto& p : t.players) p = {byte(), byte()};
    }
    const auto back = gc::parse_control(gc::write_control(m));
    ASSERT_TRUE(back);
    ASSERT_EQ(*back, m) << "message " << n;
  }
}

TEST(ReturnMessage, HandBuiltPacketParsesToEveryField) {
  const auto m = gc::parse_return(return_packet());
  ASSERT_TRUE(m);
  EXPECT_EQ(m->player_number, 3);
  EXPECT_EQ(m->team_number, 17);
  EXPECT_EQ(m->fallen, 1);
  EXPECT_EQ(m->pose[0], 1234.5f);
  EXPECT_EQ(m->pose[1], -678.25f);
  EXPECT_EQ(m->pose[2], 1.5f);
  EXPECT_EQ(m->ball_age, 2.75f);
  EXPECT_EQ(m->ball[0], 300.5f);
  EXPECT_EQ(m->ball[1], -150.25f);
}

TEST(ReturnMessage, WriteThenParseIsIdentity) {
  const Bytes b = return_packet();
  const gc::ReturnBytes w = gc::write_return(*gc::parse_return(b));
  EXPECT_EQ(Bytes(w.begin(), w.end()), b);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> mm(-5000, 5000);
  for (int n = 0; n < 500; ++n) {
    gc::ReturnMessage m;
    m.player_number = static_cast<std::uint8_t>(rng());
    m.team_number = static_cast<std::uint8_t>(rng());
    m.fallen = static_cast<std::uint8_t>(rng() & 1);
    m.pose = {mm(rng), mm(rng), mm(rng) / 1000};
    m.ball_age = mm(rng);
    m.ball = {mm(rng), mm(rng)};
    ASSERT_EQ(*gc::parse_return(gc::write_return(m)), m) << n;
  }
}

// Every malformed control packet is dropped and counted under its reason; nothing else is.
TEST(ControlMessage, EveryMalformedCaseIsIgnoredAndCounted) {
  struct Case {
    const char* what;
    Bytes bytes;
    std::uint64_t gc::ReceiveCounts::*counter;
  };
  Bytes good = control_packet();
  good[9] = 0;   // normal game phase
  good[10] = 3;  // playing
  good[11] = 0;  // no set play
  auto with = [&](std::size_t at, std::uint8_t v) {
    Bytes b = good;
    b[at] = v;
    return b;
  };
  Bytes longer = good;
  longer.push_back(0);
  const std::vector<Case> cases = {
      {"empty", {}, &gc::ReceiveCounts::wrong_size},
      {"one byte short", Bytes(good.begin(), good.end() - 1), &gc::ReceiveCounts::wrong_size},
      {"one byte long", longer, &gc::ReceiveCounts::wrong_size},
      {"a return message", return_packet(), &gc::ReceiveCounts::wrong_size},
      {"header", with(3, 'f'), &gc::ReceiveCounts::wrong_header},
      {"header case", with(0, 'r'), &gc::ReceiveCounts::wrong_header},
      {"version 17", with(4, 17), &gc::ReceiveCounts::wrong_version},
      {"version 19", with(4, 19), &gc::ReceiveCounts::wrong_version},
      {"other teams", with(18, 99), &gc::ReceiveCounts::other_teams},  // teams 99 and 18; we are 17
      {"state 6", with(10, 6), &gc::ReceiveCounts::bad_value},
      {"set play 6", with(11, 6), &gc::ReceiveCounts::bad_value},
      {"game phase 4", with(9, 4), &gc::ReceiveCounts::bad_value},
  };
  gc::ReceiveCounts counts;
  ASSERT_TRUE(gc::accept_control(good, 17, counts));
  ASSERT_TRUE(gc::accept_control(good, 18, counts)) << "either team is ours";
  EXPECT_EQ(counts.accepted, 2u);
  for (const Case& c : cases) {
    gc::ReceiveCounts one;
    EXPECT_FALSE(gc::accept_control(c.bytes, 17, one)) << c.what;
    EXPECT_EQ(one.*c.counter, 1u) << c.what;
    EXPECT_EQ(one.ignored(), 1u) << c.what;
    EXPECT_EQ(one.accepted, 0u) << c.what;
    counts += one;
  }
  EXPECT_EQ(counts.ignored(), cases.size());
  EXPECT_EQ(counts.wrong_size, 4u);
  EXPECT_EQ(counts.wrong_header, 2u);
  EXPECT_EQ(counts.wrong_version, 2u);
  EXPECT_EQ(counts.other_teams, 1u);
  EXPECT_EQ(counts.bad_value, 3u);
}

TEST(ReturnMessage, WhatTheGameControllerDropsIsCounted) {
  const Bytes good = return_packet();
  auto with = [&](std::size_t at, std::uint8_t v) {
    Bytes b = good;
    b[at] = v;
    return b;
  };
  Bytes nan = good;
  put_float(nan, 20, 0x7fc00000);
  const std::vector<std::pair<const char*, Bytes>> bad_value = {
      {"player 0", with(5, 0)}, {"player 21", with(5, 21)}, {"fallen 2", with(7, 2)}, {"NaN ball age", nan}};
  gc::ReceiveCounts counts;
  EXPECT_TRUE(gc::accept_return(good, counts));
  EXPECT_TRUE(gc::accept_return(with(5, 20), counts));
  EXPECT_FALSE(gc::accept_return(Bytes(good.begin(), good.end() - 1), counts));
  EXPECT_FALSE(gc::accept_return(control_packet(), counts));
  EXPECT_FALSE(gc::accept_return(with(2, 'R'), counts));
  EXPECT_FALSE(gc::accept_return(with(4, 3), counts));
  for (const auto& [what, b] : bad_value) EXPECT_FALSE(gc::accept_return(b, counts)) << what;
  EXPECT_EQ(counts.accepted, 2u);
  EXPECT_EQ(counts.wrong_size, 2u);
  EXPECT_EQ(counts.wrong_header, 1u);
  EXPECT_EQ(counts.wrong_version, 1u);
  EXPECT_EQ(counts.bad_value, 4u);
}

// Arbitrary bytes never crash the reader, and whatever parses writes back to the same bytes.
TEST(ControlMessage, RandomBytesNeverCrashAndRoundTripWhenFramed) {
  std::mt19937 rng(3);
  gc::ReceiveCounts counts;
  for (int n = 0; n < 2000; ++n) {
    Bytes b(rng() % 3 == 0 ? rng() % 300 : 118);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    if (b.size() >= 5 && rng() % 2) {
      std::memcpy(b.data(), "RGme", 4);
      b[4] = 18;
    }
    if (const auto m = gc::parse_control(b)) {
      const gc::ControlBytes w = gc::write_control(*m);
      ASSERT_EQ(Bytes(w.begin(), w.end()), b);
    }
    gc::accept_control(b, static_cast<std::uint8_t>(rng()), counts);
  }
  EXPECT_EQ(counts.accepted + counts.ignored(), 2000u);
}

TEST(GameControllerNames, StatesAndPenaltiesByName) {
  EXPECT_STREQ(gc::state_name(3), "playing");
  EXPECT_STREQ(gc::state_name(9), "unknown");
  EXPECT_STREQ(gc::penalty_name(6), "leaving_the_field");
  EXPECT_STREQ(gc::penalty_name(12), "other");
  EXPECT_STREQ(gc::penalty_name(15), "manual");
  EXPECT_EQ(gc::penalty_from_name("pushing"), gc::Penalty::Pushing);
  EXPECT_EQ(gc::state_from_name("set"), gc::State::Set);
  EXPECT_FALSE(gc::penalty_from_name("other"));
  EXPECT_FALSE(gc::state_from_name("Playing"));
}

}  // namespace
}  // namespace activa::test
