// The behaviours of examples/ played closed loop, as examples/README.md runs them: the ultrasound
// obstacle stop (a user's C++ primitive used from YAML) and the Any Ball Challenge.
#include "tests/player/trace.hpp"

namespace activa::test {
namespace {

const std::string kExamples = ACTIVA_SOURCE_DIR "/examples";

platform::Scenario example_scenario(const std::string& path) {
  auto s = platform::load_scenario(kExamples + "/" + path);
  EXPECT_TRUE(s.ok()) << s.message();
  return s.ok() ? *s.value : platform::Scenario{};
}

tools::SimRunOptions with(const std::string& folder, const std::string& root) {
  tools::SimRunOptions o;
  o.behaviors = {tools::default_behaviors_dir(), kExamples + "/" + folder};
  o.root = root;
  return o;
}

// Walks straight; a robot appears 1.2 m ahead at 3 s; the sonars see it in front and the robot
// stops short of it without touching it, and stays stopped.
TEST(ObstacleStopExample, WalksAndStopsBeforeARobotInFront) {
  const auto sc = example_scenario("obstacle_stop/scenarios/robot_ahead.yaml");
  ASSERT_EQ(sc.events.size(), 1u);
  const Eigen::Vector2d obstacle = sc.events[0].pose.head<2>();
  const PlayerRun run = run_traced(sc, with("obstacle_stop", "ObstacleStop"));
  ASSERT_FALSE(run.trace.empty());
  EXPECT_EQ(run.transition("ObstacleStop", "", "Walking"), 0.0) << run.transitions_text();
  EXPECT_GT(run.at(3.0).pose.x(), run.at(0.0).pose.x() + 0.15) << "walks ahead before the obstacle appears";
  const double t_stop = run.transition("ObstacleStop", "Walking", "Stopped");
  ASSERT_GT(t_stop, 3.0) << run.transitions_text();
  const double gap = distance(run.at(t_stop).pose, obstacle);
  EXPECT_LT(gap, 0.75) << "stopped near the obstacle (centre to centre)";
  EXPECT_GT(gap, 0.35) << "stopped before touching it";
  EXPECT_TRUE(run.of("collision").empty());
  EXPECT_EQ(run.transition("ObstacleStop", "Stopped", "Walking", t_stop), -1) << "the way stays blocked";
  const Sample& settled = run.at(t_stop + 1.0);
  EXPECT_LT((run.trace.back().pose.head<2>() - settled.pose.head<2>()).norm(), 0.03) << "and it stays put";
  EXPECT_GT(distance(run.trace.back().pose, obstacle), 0.35);
}

// The same walk with the robot appearing beside the path: only one sonar sees it (obstacle
// "left"), so the walker does not stop and walks on past it.
TEST(ObstacleStopExample, ARobotBesideThePathDoesNotStopIt) {
  auto sc = example_scenario("obstacle_stop/scenarios/robot_ahead.yaml");
  ASSERT_EQ(sc.events.size(), 1u);
  sc.events[0].pose = Eigen::Vector3d(-1.3, 0.6, 0.0);
  const PlayerRun run = run_traced(sc, with("obstacle_stop", "ObstacleStop"));
  ASSERT_FALSE(run.trace.empty());
  EXPECT_EQ(run.transition("ObstacleStop", "Walking", "Stopped"), -1) << run.transitions_text();
  EXPECT_GT(run.trace.back().pose.x(), -1.0) << "walked on past it";
  EXPECT_TRUE(run.of("collision").empty());
}

// Any Ball Challenge (paper 7.4): the simulator renders a purple ball (sim_purple_ball.yaml's
// colours.ball), a colour the calibration has no class for. The forward, looking for the orange
// ball, never finds it; AnyBallPlayer (Perception stimulus any_ball) finds it and walks up to it.
TEST(AnyBallExample, ThePurpleBallIsInvisibleToTheForward) {
  auto sc = example_scenario("any_ball/scenarios/purple_ball.yaml");
  sc.duration = 15;
  const PlayerRun run = run_traced(sc);
  ASSERT_FALSE(run.trace.empty());
  EXPECT_EQ(run.transition("Player", "LookForBall", "Approach"), -1) << run.transitions_text();
  for (const auto& s : run.trace) ASSERT_FALSE(s.ball_visible) << "t=" << s.t;
}

TEST(AnyBallExample, AnyBallPlayerFindsAndApproachesAPurpleBall) {
  const auto sc = example_scenario("any_ball/scenarios/purple_ball.yaml");
  const PlayerRun run = run_traced(sc, with("any_ball", "AnyBallPlayer"));
  ASSERT_FALSE(run.trace.empty());
  const Eigen::Vector2d ball = sc.ball;
  const double t_found = run.transition("AnyBallPlayer", "LookForBall", "Approach");
  ASSERT_GE(t_found, 0) << run.transitions_text();
  EXPECT_LT(t_found, 8.0) << "found within the head search";
  const double t_at = run.transition("AnyBallPlayer", "Approach", "AtBall", t_found);
  ASSERT_GT(t_at, t_found) << run.transitions_text();
  EXPECT_LT(distance(run.at(t_at).pose, ball), 0.5) << "what it walked up to is the ball";
  EXPECT_LT(distance(run.trace.back().pose, ball), 0.5) << "and it stays at the ball";
  EXPECT_GT(distance(run.at(0).pose, ball), 1.0);
  EXPECT_EQ(run.trace.back().ball_visible, true);
}

}  // namespace
}  // namespace activa::test
