// A team's links over real UDP on loopback (broadcast to 127.255.255.255, every robot bound to
// one port the test picks, so parallel test runs never hear each other), stepped as the
// simulator steps them: in each 10 ms cycle every robot polls (and sends when due), then each
// awaits what the team sent, so what a robot reads in cycle k+1 is exactly what was sent up to
// cycle k, on any machine load. Nothing sleeps.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "platform/gamecontroller/team_link.hpp"
#include "primitives/team_play.hpp"

namespace activa::test {
namespace {

namespace gc = gamecontroller;
constexpr std::uint32_t kLoopbackBroadcast = 0x7fffffff;  // 127.255.255.255

std::uint16_t free_port() {
  gc::UdpSocket s;
  EXPECT_EQ(s.open({0x7f000001, 0}), "");
  return s.local().port;
}

struct Team {
  std::vector<std::unique_ptr<gc::TeamLink>> links;
  double t = 0;

  explicit Team(int players, std::uint8_t team = 9, double min_interval = 0.5) {
    const std::uint16_t port = free_port();
    for (int p = 1; p <= players; ++p) {
      gc::TeamLinkConfig c;
      c.team_number = team;
      c.player_number = static_cast<std::uint8_t>(p);
      c.listen = {0, port};  // every address: broadcasts arrive only at a socket bound so
      c.broadcast = kLoopbackBroadcast;
      c.min_interval_s = min_interval;
      c.team_players = players;
      c.stepped = true;
      links.push_back(std::make_unique<gc::TeamLink>(c));
      EXPECT_EQ(links.back()->open(), "");
    }
  }
  std::uint64_t sent() const {
    std::uint64_t n = 0;
    for (const auto& l : links) n += l->view().sent;
    return n;
  }
  // Each robot's poll (sending when due), then each reads what the team sent in this cycle.
  void cycle() {
    const std::uint64_t before = sent();
    for (auto& l : links) l->poll(t);
    const std::uint64_t fresh = sent() - before;  // every one reaches every link, its sender's too
    for (auto& l : links) EXPECT_TRUE(l->await(l->datagrams() + fresh, t, 1.0));
    t += 0.01;
  }
  void run_until(double end) {
    while (t < end - 1e-9) cycle();
  }
};

TEST(TeamLink, TeammatesHearEachOtherAndNotThemselves) {
  Team team(3);
  for (std::size_t i = 0; i < 3; ++i) {
    gc::TeamReport r;
    r.message.ball_seen = true;
    r.message.ball_age = 0.1f;
    r.message.ball_cost = static_cast<float>(10 + i);
    team.links[i]->report(r);
  }
  team.run_until(0.02);  // everyone sent at t = 0 and read it by the second cycle
  for (std::size_t i = 0; i < 3; ++i) {
    const gc::TeamView& v = team.links[i]->view();
    EXPECT_EQ(v.sent, 1u);
    EXPECT_EQ(v.echoes, 1u) << "a broadcast comes back to its sender";
    EXPECT_EQ(team.links[i]->mates_heard(team.t), 2);
    EXPECT_FALSE(v.mates[i].has_value()) << "never our own";
    for (std::size_t j = 0; j < 3; ++j) {
      if (j == i) continue;
      ASSERT_TRUE(v.mates[j].has_value()) << i << " hears " << j;
      EXPECT_EQ(v.mates[j]->message.player_number, j + 1);
      EXPECT_EQ(v.mates[j]->message.team_number, 9);
      EXPECT_EQ(v.mates[j]->message.ball_cost, 10.0f + static_cast<float>(j));
    }
  }
}

TEST(TeamLink, SendsNoFasterThanTheTeamsBudgetLasts) {
  // Without a GameController: 1200 messages for a 1200 s game, shared by three robots, is one
  // message every 3 s each.
  EXPECT_DOUBLE_EQ(gc::send_interval(1200, 1200, 3, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(gc::send_interval(1200, 60, 3, 0.5), 0.5) << "never faster than the minimum";
  EXPECT_TRUE(std::isinf(gc::send_interval(0, 600, 3, 0.5))) << "none left: none sent";
  Team team(3);
  team.run_until(30);
  for (const auto& l : team.links) {
    EXPECT_GE(l->view().sent, 9u);
    EXPECT_LE(l->view().sent, 11u);
  }
}

TEST(TeamLink, WithTheBudgetSpentNothingIsSent) {
  Team team(2);
  gc::TeamReport r;
  r.budget_left = 0;  // as the GameController says
  r.seconds_left = 300;
  team.links[0]->report(r);
  team.run_until(5);
  EXPECT_EQ(team.links[0]->view().sent, 0u);
  EXPECT_GT(team.links[0]->view().withheld, 0u);
  EXPECT_FALSE(team.links[1]->view().mates[0].has_value());
  EXPECT_GT(team.links[1]->view().sent, 0u) << "the other still had its own count";
}

TEST(TeamLink, HostileDatagramsAreCountedAndChangeNothing) {
  Team team(2);
  team.run_until(0.02);
  const gc::TeamMessage before = team.links[1]->view().mates[0]->message;
  gc::UdpSocket attacker;
  ASSERT_EQ(attacker.open({0x7f000001, 0}), "");
  const gc::Endpoint to{kLoopbackBroadcast, team.links[1]->local().port};  // as a teammate would
  gc::TeamMessage forged = before;
  forged.ball_cost = 0;
  forged.team_number = 10;  // another team
  const auto other_team = gc::write_team_message(forged);
  forged.team_number = 9;
  forged.pose[0] = std::numeric_limits<float>::quiet_NaN();
  const auto nan = gc::write_team_message(forged);
  const std::vector<std::uint8_t> oversize(200, 'A'), tiny{1, 2, 3};
  std::uint64_t expected = team.links[1]->datagrams();
  for (const auto* b : {&oversize, &tiny}) ASSERT_TRUE(attacker.send_to(*b, to));
  ASSERT_TRUE(attacker.send_to(other_team, to));
  ASSERT_TRUE(attacker.send_to(nan, to));
  expected += 4;
  ASSERT_TRUE(team.links[1]->await(expected, team.t, 1.0));
  const gc::TeamView& v = team.links[1]->view();
  EXPECT_EQ(v.counts.wrong_size, 2u);
  EXPECT_EQ(v.counts.other_teams, 1u);
  EXPECT_EQ(v.counts.bad_value, 1u);
  EXPECT_EQ(v.mates[0]->message, before);
}

TEST(TeamLink, ATeammateNotHeardForAWhileIsForgotten) {
  Team team(2, 9, /*min_interval=*/0.5);
  team.run_until(0.02);
  EXPECT_EQ(team.links[1]->mates_heard(team.t), 1);
  EXPECT_EQ(team.links[1]->mates_heard(team.t + 4.5), 0) << "forget_after_s is 4";
}

// Who goes for the ball (primitives/team_play.hpp).
gc::TeamView claims(std::uint8_t player, double cost, bool chasing = true, bool fallen = false, double heard = 0) {
  gc::TeamView v;
  gc::TeamMessage m;
  m.player_number = player;
  m.chasing = chasing;
  m.fallen = fallen;
  m.ball_cost = static_cast<float>(cost);
  v.mates[player - 1u] = gc::Teammate{m, heard};
  return v;
}

TEST(TeamPlay, OfTwoRobotsThatBothClaimTheBallExactlyOneYields) {
  for (int i = 0; i < 200; ++i) {
    const double a = 0.37 * i, b = 0.5 * (i % 23);  // costs from 0 to 74 s, ties and near-ties among them
    const bool a_yields = primitives::leave_ball_to_mate(claims(2, b), 1, a, 0, 4);
    const bool b_yields = primitives::leave_ball_to_mate(claims(1, a), 2, b, 0, 4);
    EXPECT_NE(a_yields, b_yields) << a << " vs " << b;
    if (std::abs(a - b) > primitives::kCostHysteresis_s) {
      EXPECT_EQ(b_yields, b > a) << a << " vs " << b;
    }
  }
}

TEST(TeamPlay, OnlyAClaimingStandingRecentTeammateTakesTheBall) {
  EXPECT_TRUE(primitives::leave_ball_to_mate(claims(2, 3), 1, 10, 1, 4));
  EXPECT_FALSE(primitives::leave_ball_to_mate(claims(2, 3, /*chasing=*/false), 1, 10, 1, 4));
  EXPECT_FALSE(primitives::leave_ball_to_mate(claims(2, 3, true, /*fallen=*/true), 1, 10, 1, 4));
  EXPECT_FALSE(primitives::leave_ball_to_mate(claims(2, 3, true, false, /*heard=*/0), 1, 10, 5, 4)) << "stale";
  EXPECT_FALSE(primitives::leave_ball_to_mate(gc::TeamView{}, 1, 10, 1, 4)) << "alone";
}

TEST(TeamPlay, TheCostIsTheTimeToTurnAndWalkToTheBall) {
  const platform::WalkLimits walk{0.2, 0.1, 0.5};
  EXPECT_DOUBLE_EQ(primitives::ball_cost(true, 0.2, 1.0, 0.0, false, walk), 5.0);
  EXPECT_DOUBLE_EQ(primitives::ball_cost(true, 0.2, 1.0, -1.0, false, walk), 7.0);
  EXPECT_DOUBLE_EQ(primitives::ball_cost(true, 0.2, 1.0, 0.0, true, walk), 5.0 + primitives::kFallenCost_s);
  EXPECT_EQ(primitives::ball_cost(false, -1, 0, 0, false, walk), primitives::kNoBallCost);
  EXPECT_EQ(primitives::ball_cost(true, primitives::kBallFresh_s + 1, 1, 0, false, walk), primitives::kNoBallCost);
}

}  // namespace
}  // namespace activa::test
