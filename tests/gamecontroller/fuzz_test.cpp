// Fuzzing the GameController's readers as a plain test: packets from the network are whatever
// anyone sends, so good packets with a few random bytes changed, cut or lengthened (which reach
// the checks past the framing, unlike fully random bytes) go through each reader with a fixed
// seed. Whatever a reader accepts must be a message the league defines; everything else must be
// counted, exactly once. A failure prints the seed's iteration, so it can be replayed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "platform/gamecontroller/robot_link.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;
using Bytes = std::vector<std::uint8_t>;
constexpr std::uint8_t kUs = 17;
constexpr std::uint32_t kLoopback = 0x7f000001;

Bytes good_control() {
  gc::ControlMessage m;
  m.state = static_cast<std::uint8_t>(gc::State::Playing);
  m.teams[0].team_number = kUs;
  m.teams[1].team_number = 40;
  const gc::ControlBytes b = gc::write_control(m);
  return {b.begin(), b.end()};
}

Bytes good_return() {
  gc::ReturnMessage m;
  m.player_number = 3;
  m.team_number = kUs;
  m.pose = {100, -200, 0.5f};
  m.ball_age = 1.5f;
  m.ball = {300, 40};
  const gc::ReturnBytes b = gc::write_return(m);
  return {b.begin(), b.end()};
}

// A few bytes set to random values; sometimes cut short or lengthened as well.
Bytes mutate(Bytes b, std::mt19937& rng) {
  const int changes = 1 + static_cast<int>(rng() % 4);
  for (int i = 0; i < changes; ++i) b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
  switch (rng() % 8) {
    case 0: b.resize(rng() % b.size()); break;
    case 1: b.resize(b.size() + 1 + rng() % 600, static_cast<std::uint8_t>(rng())); break;
    default: break;
  }
  return b;
}

TEST(GameControllerFuzz, MutatedControlMessagesAreAcceptedOnlyWhenTheLeagueDefinesThem) {
  std::mt19937 rng(16);
  const Bytes good = good_control();
  gc::ReceiveCounts counts;
  constexpr int kRuns = 20000;
  for (int n = 0; n < kRuns; ++n) {
    const Bytes b = mutate(good, rng);
    const auto m = gc::accept_control(b, kUs, counts);
    if (!m) continue;
    ASSERT_EQ(b.size(), gc::kControlSize) << n;
    ASSERT_EQ(std::memcmp(b.data(), "RGme", 4), 0) << n;
    ASSERT_EQ(b[4], gc::kControlVersion) << n;
    ASSERT_GE(m->team_index(kUs), 0) << n;
    ASSERT_LE(m->state, static_cast<std::uint8_t>(gc::State::Standby)) << n;
    ASSERT_LE(m->set_play, static_cast<std::uint8_t>(gc::SetPlay::PenaltyKick)) << n;
    ASSERT_LE(m->game_phase, static_cast<std::uint8_t>(gc::GamePhase::Timeout)) << n;
    const gc::ControlBytes w = gc::write_control(*m);
    ASSERT_EQ(Bytes(w.begin(), w.end()), b) << n;
  }
  EXPECT_EQ(counts.accepted + counts.ignored(), static_cast<std::uint64_t>(kRuns));
  // Both sides of every check were reached.
  EXPECT_GT(counts.accepted, 0u);
  EXPECT_GT(counts.wrong_size, 0u);
  EXPECT_GT(counts.wrong_header, 0u);
  EXPECT_GT(counts.wrong_version, 0u);
  EXPECT_GT(counts.other_teams, 0u);
  EXPECT_GT(counts.bad_value, 0u);
}

TEST(GameControllerFuzz, MutatedReturnMessagesAreAcceptedOnlyWhenTheGameControllerWould) {
  std::mt19937 rng(39);
  const Bytes good = good_return();
  gc::ReceiveCounts counts;
  constexpr int kRuns = 20000;
  for (int n = 0; n < kRuns; ++n) {
    const Bytes b = mutate(good, rng);
    const auto m = gc::accept_return(b, counts);
    if (!m) continue;
    ASSERT_EQ(b.size(), gc::kReturnSize) << n;
    ASSERT_GE(m->player_number, 1) << n;
    ASSERT_LE(m->player_number, gc::kMaxPlayers) << n;
    ASSERT_LE(m->fallen, 1) << n;
    ASSERT_FALSE(std::isnan(m->ball_age)) << n;
    for (float v : m->pose) ASSERT_FALSE(std::isnan(v)) << n;
    for (float v : m->ball) ASSERT_FALSE(std::isnan(v)) << n;
    const gc::ReturnBytes w = gc::write_return(*m);
    ASSERT_EQ(Bytes(w.begin(), w.end()), b) << n;
  }
  EXPECT_EQ(counts.accepted + counts.ignored(), static_cast<std::uint64_t>(kRuns));
  EXPECT_GT(counts.accepted, 0u);
  EXPECT_GT(counts.bad_value, 0u);
}

// The robot's link over loopback: mutated datagrams of any size (larger than its buffer too)
// are each counted once, and what the loop side sees is always a message of our game.
TEST(GameControllerFuzz, TheLinkCountsEveryMutatedDatagramAndKeepsOnlyOurGame) {
  gc::UdpSocket gamecontroller;  // sends the datagrams; the link's answers come back to it
  ASSERT_EQ(gamecontroller.open({kLoopback, 0}), "");
  gc::LinkConfig c;
  c.team_number = kUs;
  c.listen = {kLoopback, 0};
  c.return_port = gamecontroller.local().port;
  gc::RobotLink link(c);
  ASSERT_EQ(link.open(), "");

  std::mt19937 rng(3838);
  const Bytes good = good_control();
  std::uint64_t sent = 0;
  double t = 0;
  for (int n = 0; n < 2000; ++n) {
    // A few datagrams per cycle, fewer than the socket's receive buffer holds.
    for (int k = 0; k < 4; ++k) sent += gamecontroller.send_to(mutate(good, rng), link.local());
    link.poll(t);
    t += 0.01;
    gc::LinkView v;
    ASSERT_TRUE(link.view(v));
    ASSERT_EQ(v.counts.accepted + v.counts.ignored(), sent) << n;
    if (v.counts.accepted == 0) continue;
    ASSERT_GE(v.message.team_index(kUs), 0) << n;
    ASSERT_LE(v.message.state, static_cast<std::uint8_t>(gc::State::Standby)) << n;
  }
  gc::LinkView v;
  ASSERT_TRUE(link.view(v));
  EXPECT_GT(v.counts.accepted, 0u);
  EXPECT_GT(v.counts.wrong_size, 0u);
}

}  // namespace
}  // namespace activa::test
