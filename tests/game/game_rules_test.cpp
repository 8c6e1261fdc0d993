// The league's rules, played closed loop: the Game behaviour on the simulated robot against the
// simulated GameController over loopback UDP, on simulated time (deterministic per seed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/game/game_run.hpp"

namespace activa::test {
namespace {

constexpr double kCentreCircle = 0.6;
constexpr double kBodyRadius = 0.1;
constexpr double kSetAt = 2 + 45;     // initial 2 s, ready 45 s
constexpr double kPlayingAt = kSetAt + 5;

platform::GameScript league(bool we_kick_off) {
  platform::GameScript g;
  g.we_kick_off = we_kick_off;
  return g;
}

// Legal at the kick-off: in the own half, and outside the centre circle unless we kick off.
bool legal(const Eigen::Vector3d& p, bool we_kick_off) {
  const bool own_half = p.x() < 0;
  const bool outside_circle = p.head<2>().norm() > kCentreCircle + kBodyRadius;
  return own_half && (we_kick_off || outside_circle);
}

// From random starts anywhere in the own half, facing anywhere: at the end of READY the robot
// stands at a legal kick-off position near its target, and in SET it does not walk. One test
// per start and kick-off side, so that ctest spreads the twelve games over the cores.
struct Start {
  std::uint64_t seed;
  bool ours;  // we kick off
};

class KickoffPosition : public ::testing::TestWithParam<Start> {};

TEST_P(KickoffPosition, ReadyEndsAtALegalKickoffPositionWithin45sAndSetHasNoMotion) {
  const auto [seed, ours] = GetParam();
  const GameRun g = run_game(game_start(seed, kPlayingAt + 0.5, league(ours)));
  ASSERT_FALSE(g.samples.empty());
  const double set_at = g.record("state set");
  ASSERT_NEAR(set_at, kSetAt, 0.05) << g.records_text();
  const GameSample& end_of_ready = g.at(set_at);
  const Eigen::Vector2d target(ours ? -0.3 : -1.0, 0.0);
  const double off = (end_of_ready.pose.head<2>() - target).norm();
  double arrived_at = -1;
  for (const auto& s : g.samples)
    if (s.arrived && s.game == "Ready") {
      arrived_at = s.t;
      break;
    }
  char line[200];
  std::snprintf(line, sizeof line,
                "seed %llu %s kick-off: start (%+.2f, %+.2f, %+.2f) -> (%+.2f, %+.2f, %+.2f), %.2f m from the "
                "target, there %.1f s into READY",
                static_cast<unsigned long long>(seed), ours ? "our" : "their", g.samples.front().pose.x(),
                g.samples.front().pose.y(), g.samples.front().pose.z(), end_of_ready.pose.x(), end_of_ready.pose.y(),
                end_of_ready.pose.z(), off, arrived_at < 0 ? -1.0 : arrived_at - 2.0);
  std::printf("%s\n", line);
  EXPECT_TRUE(legal(end_of_ready.pose, ours) && end_of_ready.upright) << "ILLEGAL: " << line;
  EXPECT_LT(off, 0.5) << line;
  EXPECT_LT(std::abs(end_of_ready.pose.z()), 0.5) << "facing the opponent goal: " << line;
  // SET: the Game stands from its first cycle; the walk has stopped half a second in, and
  // from then on the robot stays where it is until PLAYING.
  EXPECT_EQ(g.at(set_at + 0.011).game, "Set");
  const GameSample& settled = g.at(set_at + 0.5);
  for (const auto& s : g.samples) {
    if (s.t < set_at + 0.5 || s.t >= kPlayingAt - 0.01) continue;
    ASSERT_FALSE(s.walking) << "walking at " << s.t << " in SET: " << line;
    ASSERT_LT((s.pose - settled.pose).norm(), 0.01) << "moved at " << s.t << " in SET: " << line;
  }
}

std::vector<Start> starts() {
  std::vector<Start> out;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (const bool ours : {true, false}) out.push_back({seed, ours});
  return out;
}

INSTANTIATE_TEST_SUITE_P(GameRules, KickoffPosition, ::testing::ValuesIn(starts()),
                         [](const ::testing::TestParamInfo<Start>& i) {
                           return "seed" + std::to_string(i.param.seed) + (i.param.ours ? "_our_kickoff" : "_their_kickoff");
                         });

}  // namespace
}  // namespace activa::test

namespace activa::test {
namespace {

// Penalised 8 s into PLAYING: the robot is taken off the field and stops in that same cycle,
// stands until the penalty is over, is put back at the side line and walks in before playing.
TEST(GameRules, APenalisedRobotStopsWithinOneCycleAndResumesFromTheSideLine) {
  const GameRun g = run_game(load_test_scenario("game_penalty"));
  ASSERT_FALSE(g.samples.empty());
  const double penalised_at = g.record("penalised pushing");
  const double back_at = g.record("unpenalised");
  ASSERT_NEAR(penalised_at, 60.0, 0.011) << g.records_text();
  ASSERT_NEAR(back_at, 80.0, 0.05) << g.records_text();
  EXPECT_EQ(g.at(penalised_at - 0.5).game, "Playing");
  // The first cycle that hears of the penalty: the Game is in Penalised and the walk is off.
  const GameSample* first = nullptr;
  for (const auto& s : g.samples)
    if (s.penalised) {
      first = &s;
      break;
    }
  ASSERT_TRUE(first);
  EXPECT_LE(first->t, penalised_at + 0.011) << "the penalty reaches the robot in the cycle it is given";
  EXPECT_EQ(first->game, "Penalised");
  EXPECT_FALSE(first->walking);
  EXPECT_NEAR(std::abs(first->pose.y()), 2.0 + 0.5, 1e-6) << "off the field beside the side line";
  for (const auto& s : g.samples) {
    if (s.t < first->t || s.t >= back_at - 0.005) continue;
    ASSERT_EQ(s.game, "Penalised") << s.t;
    ASSERT_FALSE(s.walking) << s.t;
    ASSERT_LT((s.pose - first->pose).norm(), 1e-6) << "moved while penalised at " << s.t;
  }
  // Back at the side line of its own half, facing the field; it walks in, then plays.
  const GameSample& back = g.at(back_at);
  EXPECT_NEAR(back.pose.x(), -1.5, 1e-6);
  EXPECT_NEAR(std::abs(back.pose.y()), 2.0, 1e-6);
  EXPECT_EQ(g.at(back_at + 0.011).game, "Reenter");
  const double playing_again = g.run.transition("Game", "Reenter", "Playing", back_at);
  EXPECT_NEAR(playing_again, back_at + 5.0, 0.2);
  EXPECT_LT(std::abs(g.at(playing_again).pose.y()), 2.0 - 0.25) << "walked into the field";
  EXPECT_FALSE(g.at(playing_again).penalised);
}

// We score: the GameController goes to READY with the kick-off for the other team, and the robot
// walks back from the opponent's goal to its own half, outside the centre circle, before SET.
TEST(GameRules, AfterAGoalTheRobotWalksBack) {
  const GameRun g = run_game(load_test_scenario("game_goal"));
  ASSERT_FALSE(g.samples.empty());
  const double goal_at = g.record("goal ours");
  ASSERT_GT(goal_at, 0) << "no goal: " << g.records_text() << g.run.transitions_text();
  const double ready_at = g.record("state ready", goal_at);
  const double set_at = g.record("state set", goal_at);
  ASSERT_NEAR(ready_at, goal_at, 0.011) << g.records_text();
  ASSERT_NEAR(set_at, ready_at + 45, 0.05) << g.records_text();
  EXPECT_GT(g.at(goal_at).pose.x(), 1.5) << "it scored from the opponent's half";
  EXPECT_EQ(g.at(ready_at + 0.011).game, "Ready");
  const GameSample& end = g.at(set_at);
  std::printf("goal at %.1f s from (%+.2f, %+.2f); at SET (%.1f s) at (%+.2f, %+.2f, %+.2f)\n", goal_at,
              g.at(goal_at).pose.x(), g.at(goal_at).pose.y(), set_at, end.pose.x(), end.pose.y(), end.pose.z());
  EXPECT_TRUE(legal(end.pose, /*we_kick_off=*/false)) << end.pose.transpose();
  EXPECT_LT((end.pose.head<2>() - Eigen::Vector2d(-1.0, 0)).norm(), 0.5);
  EXPECT_TRUE(end.upright);
}

// Their kick-off: in PLAYING the robot holds until the ball moved (their kicker played it) or
// 10 s passed, whichever is first.
TEST(GameRules, AfterTheirKickoffTheRobotWaitsForTheBallOrTenSeconds) {
  platform::Scenario moved = load_test_scenario("game_their_kickoff");
  platform::Scenario still = moved;
  still.events.clear();
  still.duration = kPlayingAt + 11;
  for (const auto* sc : {&moved, &still}) {
    const bool ball_moves = !sc->events.empty();
    SCOPED_TRACE(ball_moves ? "the ball moves at 55 s" : "the ball stays");
    const GameRun g = run_game(*sc);
    ASSERT_FALSE(g.samples.empty());
    const double playing_at = g.record("state playing");
    ASSERT_NEAR(playing_at, kPlayingAt, 0.05) << g.records_text();
    EXPECT_EQ(g.at(playing_at + 0.011).game, "WaitKickoff");
    const double plays = g.run.transition("Game", "WaitKickoff", "Playing", playing_at);
    ASSERT_GT(plays, 0) << g.run.transitions_text();
    if (ball_moves) {
      EXPECT_GT(plays, 55.0);
      EXPECT_LT(plays, 56.5) << "plays once it sees the ball move";
    } else {
      EXPECT_NEAR(plays, playing_at + 10, 0.05);
    }
    for (const auto& s : g.samples) {
      if (s.t <= playing_at + 0.5 || s.t >= plays) continue;
      ASSERT_FALSE(s.walking) << "walked while waiting at " << s.t;
    }
  }
}

}  // namespace
}  // namespace activa::test

namespace activa::test {
namespace {

// The simulator's referee: a robot well beyond a line while the game is on is penalised for
// leaving the field, taken off beside the side line for the penalty's time, then put back on
// the side line of its own half, where it is in play (not penalised again) and walks in.
TEST(GameRules, ARobotThatLeftTheFieldIsPenalisedAndComesBackAtTheSideLine) {
  platform::Scenario sc = platform::random_start(2, 25);
  sc.robot_pose = Eigen::Vector3d(0.5, 2.0 + platform::sim::SimGame::kLeaveMargin + 0.15, M_PI / 2);  // facing out
  platform::GameScript game;
  game.penalty_s = 10;
  game.events.push_back({});
  game.events.back().kind = platform::GameEvent::Kind::State;
  game.events.back().state = gamecontroller::State::Playing;
  sc.game = game;
  const GameRun g = run_game(sc);
  ASSERT_FALSE(g.samples.empty());
  const double penalised_at = g.record("penalised leaving_the_field");
  const double back_at = g.record("unpenalised");
  ASSERT_GE(penalised_at, 0) << g.records_text();
  EXPECT_LE(penalised_at, 0.011) << "penalised in the first cycle it is out: " << g.records_text();
  ASSERT_NEAR(back_at, penalised_at + 10, 0.05) << g.records_text();
  EXPECT_LT(g.record("penalised leaving_the_field", back_at), 0) << "back on the side line it is in play: "
                                                                 << g.records_text();
  const GameSample& off = g.at(penalised_at + 0.011);
  EXPECT_EQ(off.game, "Penalised");
  EXPECT_TRUE(off.penalised);
  EXPECT_NEAR(off.pose.y(), 2.0 + 0.5, 1e-6) << "beside the side line it left by";
  const GameSample& back = g.at(back_at);
  EXPECT_NEAR(back.pose.x(), -1.5, 1e-6) << "in its own half";
  EXPECT_NEAR(std::abs(back.pose.y()), 2.0, 1e-6);
  EXPECT_EQ(g.at(back_at + 0.011).game, "Reenter");
  EXPECT_LT(std::abs(g.at(back_at + 5.5).pose.y()), 2.0 - 0.25) << "walked into the field";
}

}  // namespace
}  // namespace activa::test
