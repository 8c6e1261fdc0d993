// End to end over loopback UDP: the simulated GameController and the robot's link in one closed
// loop run. The robot's return messages arrive at about 1 Hz with a pose and a ball that match
// the simulator's ground truth, and they stop 2 s after the GameController goes quiet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/game/game_run.hpp"

namespace activa::test {
namespace {

constexpr double kQuietAt = 70;  // the GameController is switched off (18 s into PLAYING)

// The simulator's pose sample (every 0.5 s in the event log) nearest to t.
const LogEvent* truth_near(const GameRun& g, double t) {
  const LogEvent* best = nullptr;
  for (const auto& e : g.run.log)
    if (e.type == "pose" && (!best || std::abs(e.t - t) < std::abs(best->t - t))) best = &e;
  return best && std::abs(best->t - t) <= 0.25 + 1e-6 ? best : nullptr;
}

TEST(GameLoopback, ReturnMessagesAtAboutOneHertzWithPlausiblePoseAndBallUntilTheGameControllerStops) {
  platform::Scenario sc = platform::random_start(3, 80);
  sc.game = platform::GameScript{};
  const GameRun g = run_game(sc, [](tools::GameSession& s, double t) {
    if (t >= kQuietAt) s.game()->controller().silence(true);
  });
  ASSERT_FALSE(g.samples.empty());
  ASSERT_FALSE(g.returns.empty());
  EXPECT_EQ(g.return_counts.ignored(), 0u) << "every answer is one the GameController accepts";
  EXPECT_EQ(g.link.counts.ignored(), 0u);

  // About once a second from the first control message until 2 s after the last one.
  std::size_t before_quiet = 0;
  for (std::size_t i = 0; i < g.returns.size(); ++i) {
    if (g.returns[i].t < kQuietAt) ++before_quiet;
    if (i == 0) continue;
    const double gap = g.returns[i].t - g.returns[i - 1].t;
    EXPECT_GE(gap, 0.9) << i;
    EXPECT_LE(gap, 1.1) << i;
  }
  EXPECT_NEAR(static_cast<double>(before_quiet), kQuietAt, 1.5);
  EXPECT_LE(g.returns.back().t, kQuietAt + 2.0 + 0.02) << "answers stop 2 s after the last control message";
  EXPECT_GE(g.returns.back().t, kQuietAt - 0.5 + 1.0);
  EXPECT_FALSE(g.link.connected);
  EXPECT_EQ(g.at(kQuietAt + 2.6).gc_state, "playing") << "on its own it plays";

  // Pose: while it walks to its kick-off position and waits in SET it looks for goals, so the
  // pose it reports is where it is; later it is the last one the goals gave, on the field.
  double worst_pose = 0, worst_heading = 0, worst_ball = 0;
  int ball_checked = 0;
  for (const auto& r : g.returns) {
    const LogEvent* truth = truth_near(g, r.t);
    ASSERT_TRUE(truth) << r.t;
    const Eigen::Vector3d p(truth->j["x"], truth->j["y"], truth->j["theta"]);
    const gamecontroller::ReturnMessage& m = r.message;
    EXPECT_EQ(m.team_number, 5);
    EXPECT_EQ(m.player_number, 1);
    EXPECT_EQ(m.fallen, truth->j["fallen"].get<bool>() ? 1 : 0) << r.t;
    const Eigen::Vector2d reported(m.pose[0] / 1000.0, m.pose[1] / 1000.0);
    EXPECT_LE(std::abs(reported.x()), 3.0 + 0.7) << r.t;
    EXPECT_LE(std::abs(reported.y()), 2.0 + 0.7) << r.t;
    if (r.t > 20 && r.t < 52) {
      worst_pose = std::max(worst_pose, (reported - p.head<2>()).norm());
      worst_heading = std::max(worst_heading, std::abs(std::remainder(m.pose[2] - p.z(), 2 * M_PI)));
    }
    // Ball: seen within the last 0.3 s, relative to the robot as the simulator has it.
    if (m.ball_age >= 0 && m.ball_age < 0.3) {
      const Eigen::Vector2d ball(truth->j["ball_x"], truth->j["ball_y"]);
      const Eigen::Vector2d d = ball - p.head<2>();
      const Eigen::Vector2d rel(std::cos(p.z()) * d.x() + std::sin(p.z()) * d.y(), -std::sin(p.z()) * d.x() + std::cos(p.z()) * d.y());
      const double err = (Eigen::Vector2d(m.ball[0] / 1000.0, m.ball[1] / 1000.0) - rel).norm();
      EXPECT_LT(err, 0.1 + 0.15 * rel.norm()) << "ball at " << r.t << ": reported (" << m.ball[0] << ", " << m.ball[1]
                                             << ") mm, truth " << rel.transpose() * 1000;
      worst_ball = std::max(worst_ball, err);
      ++ball_checked;
    }
  }
  std::printf("%zu return messages (%zu before the GameController stopped at %.0f s); READY/SET pose error up to %.2f m "
              "and %.1f deg; ball checked in %d, error up to %.2f m\n",
              g.returns.size(), before_quiet, kQuietAt, worst_pose, worst_heading * 180 / M_PI, ball_checked, worst_ball);
  EXPECT_LT(worst_pose, 0.3);
  EXPECT_LT(worst_heading, 0.35);
  EXPECT_GE(ball_checked, 5);
}

}  // namespace
}  // namespace activa::test
