// The paper's experiments (section 7) as closed-loop scenario tests: the forward Player from
// behaviors/ in the seeded simulator, with the event sequences of the paper's figures asserted
// on the event log and on a per-cycle trace. Scenarios: tests/data/scenarios/*.yaml (each can
// be watched with `build/activa sim --scenario tests/data/scenarios/NAME.yaml`).
#include <algorithm>

#include "tests/player/trace.hpp"

namespace activa::test {
namespace {

Eigen::Vector2d ball_of(const platform::Scenario& s) { return s.ball; }

// Paper 7.3, Fig. 29: the ball is out of the bottom camera's reach (1.8 m away, 56 degrees to
// the left). SearchBall sweeps with the bottom camera first and sees nothing, switches to the
// top camera, finds the ball; the Player goes from LookForBall to Approach and walks to it.
TEST(PaperExperiments, BallSearchBottomCameraFirstThenTopFindsTheBallAndApproaches) {
  const auto sc = load_test_scenario("ball_search");
  const PlayerRun run = run_traced(sc);
  ASSERT_FALSE(run.trace.empty());
  const auto switches = run.of("camera_switch");
  ASSERT_FALSE(switches.empty()) << run.transitions_text();
  EXPECT_EQ(switches[0].j.value("camera", ""), "top") << "the first switch goes from the bottom camera to the top one";
  const double t_top = switches[0].t;
  EXPECT_GE(t_top, 2.5) << "a whole head sweep with the bottom camera first";
  for (const auto& s : run.trace) {
    if (s.t >= t_top - 1e-3) break;
    EXPECT_EQ(s.camera, "bottom") << "t=" << s.t;
    EXPECT_EQ(s.player, "LookForBall") << "t=" << s.t;
    EXPECT_EQ(s.search, "HeadSearch") << "t=" << s.t;
    EXPECT_FALSE(s.ball_visible) << "t=" << s.t << ": the ball is beyond the bottom camera's reach";
  }
  const double t_found = run.transition("Player", "LookForBall", "Approach");
  ASSERT_GT(t_found, t_top) << "found after the switch to the top camera\n" << run.transitions_text();
  EXPECT_LT(t_found, t_top + 3.0) << "found during the top camera's sweep\n" << run.transitions_text();
  EXPECT_EQ(run.at(t_found).camera, "top");
  EXPECT_EQ(run.transition("SearchBall", "HeadSearch", "BodySearch"), -1) << "no need to turn the body";
  // The approach follows: the Player keeps to Approach and gets closer to the ball.
  const Eigen::Vector2d ball = ball_of(sc);
  const Sample& found = run.at(t_found);
  const Sample& end = run.trace.back();
  for (const auto& s : run.trace)
    if (s.t > t_found + 0.05) {
      EXPECT_EQ(s.player, "Approach") << "t=" << s.t << "\n" << run.transitions_text();
    }
  EXPECT_LT(distance(end.pose, ball), distance(found.pose, ball) - 0.4)
      << "walked towards the ball: from " << distance(found.pose, ball) << " m to " << distance(end.pose, ball) << " m";
}

// Paper Fig. 30: walking straight at a ball a little to the left, the bearing grows as the robot
// closes in; FollowBall turns exactly when |head pan| passes 35 degrees (its turn_threshold_deg),
// turns towards the ball's side, and walks straight again once the pan is back under 12.
TEST(PaperExperiments, FollowBallTurnsWhenThePanPasses35Degrees) {
  const PlayerRun run = run_traced(load_test_scenario("turn_at_35"));
  ASSERT_FALSE(run.trace.empty());
  const double t_straight = run.transition("FollowBall", "", "Straight");
  const double t_turn = run.transition("FollowBall", "Straight", "Turn");
  ASSERT_GE(t_straight, 0) << run.transitions_text();
  ASSERT_GT(t_turn, t_straight + 3.0) << "walks straight first, the pan growing gradually\n" << run.transitions_text();
  double max_pan_straight = 0;
  for (const auto& s : run.trace) {
    if (s.t < t_straight || s.t >= t_turn - 1e-3) continue;
    EXPECT_EQ(s.follow, "Straight");
    // FollowBall steps at 10 Hz: the pan may pass the threshold up to one period before it
    // looks; at the head's speed here that is well under a degree.
    EXPECT_LE(std::abs(s.pan_deg), 36.0) << "t=" << s.t << ": still straight with the pan beyond 35";
    max_pan_straight = std::max(max_pan_straight, std::abs(s.pan_deg));
  }
  EXPECT_GT(max_pan_straight, 33.0) << "the pan came up to the threshold while walking straight";
  const Sample& turn = run.at(t_turn);
  EXPECT_EQ(turn.follow, "Turn");
  EXPECT_GT(std::abs(turn.pan_deg), 35.0) << "the turn happens when |pan| > 35";
  EXPECT_GT(turn.pan_deg, 0) << "the ball is on the left";
  // Turning left (towards the ball) until the pan is small again.
  const double t_back = run.transition("FollowBall", "Turn", "Straight", t_turn);
  ASSERT_GT(t_back, t_turn) << run.transitions_text();
  EXPECT_GT(run.at(t_back).pose.z(), turn.pose.z() + 0.2) << "turned left, towards the ball";
  EXPECT_LE(std::abs(run.at(t_back).pan_deg), 12.5);
}

// Paper 7.5: the ball is far ahead; the top camera finds it and the Player approaches it with
// the top camera while the head tilts down. Close to the robot the ball drops out of the top
// camera's image: the Player goes back to LookForBall, whose search starts with the bottom
// camera, finds the ball again with it, and the approach continues to the ball.
TEST(PaperExperiments, BallLostCloseToTheRobotIsFoundAgainWithTheBottomCamera) {
  const auto sc = load_test_scenario("lost_close");
  const PlayerRun run = run_traced(sc);
  ASSERT_FALSE(run.trace.empty());
  const Eigen::Vector2d ball = ball_of(sc);
  const double t_found = run.transition("Player", "LookForBall", "Approach");
  ASSERT_GE(t_found, 0) << run.transitions_text();
  EXPECT_EQ(run.at(t_found).camera, "top") << "far away: found with the top camera";
  EXPECT_GT(distance(run.at(t_found).pose, ball), 2.0);
  const double t_lost = run.transition("Player", "Approach", "LookForBall", t_found);
  ASSERT_GT(t_lost, t_found) << "the top camera loses the ball when close\n" << run.transitions_text();
  for (const auto& s : run.trace)
    if (s.t >= t_found && s.t < t_lost - 1e-3) {
      EXPECT_EQ(s.camera, "top") << "t=" << s.t << ": approached with the top camera";
    }
  EXPECT_LT(distance(run.at(t_lost).pose, ball), 1.0) << "lost close to the robot";
  const double t_seek = run.transition("Player", "Approach", "SeekNet", t_found);
  EXPECT_TRUE(t_seek < 0 || t_seek > t_lost) << "did not reach the ball before losing it";
  double t_bottom = -1;
  for (const auto& e : run.of("camera_switch"))
    if (e.t >= t_lost && e.j.value("camera", "") == "bottom") {
      t_bottom = e.t;
      break;
    }
  ASSERT_GE(t_bottom, t_lost) << run.transitions_text();
  EXPECT_LT(t_bottom, t_lost + 0.2) << "the search starts with the bottom camera";
  const double t_again = run.transition("Player", "LookForBall", "Approach", t_lost);
  ASSERT_GT(t_again, t_bottom) << run.transitions_text();
  EXPECT_EQ(run.at(t_again).camera, "bottom") << "found again with the bottom camera";
  EXPECT_LT(t_again, t_bottom + 3.0) << "within the bottom camera's first sweep";
  const double t_at_ball = run.transition("Player", "Approach", "SeekNet", t_again);
  EXPECT_GT(t_at_ball, t_again) << "the approach continues to the ball\n" << run.transitions_text();
  if (t_at_ball > 0) {
    EXPECT_LT(distance(run.at(t_at_ball).pose, ball), 0.45);
  }
}

// Paper Fig. 31: kick selection from where the net is.
struct KickChoice {
  std::string movement;  // the first kick played
  std::string player_kick;  // the Player's `kick` output during Kick
  double net_pan = 0;       // SearchNet.net_pan_deg when the Player chose
  std::vector<LogEvent> kicks;
};

KickChoice first_kick(const PlayerRun& run) {
  KickChoice k;
  const double t_kick = run.transition("Player", "SeekNet", "Kick");
  EXPECT_GE(t_kick, 0) << run.transitions_text();
  for (const auto& s : run.trace)
    if (s.t > t_kick && s.player == "Kick") {
      k.player_kick = s.kick;
      break;
    }
  for (const auto& e : run.log)
    if (e.type == "transition" && e.j.value("component", "") == "SearchNet" && e.j.value("to", "") == "Done" && e.t <= t_kick)
      k.net_pan = std::stod(e.j["outputs"].value("net_pan_deg", "0"));
  for (const auto& e : run.of("movement"))
    if (!e.j.value("getting_up", false)) {
      k.movement = e.j.value("name", "");
      break;
    }
  k.kicks = run.of("kick");
  return k;
}

// The robot faces the side line, the ball at its feet, the sky-blue net it attacks to its right:
// a lateral kick with the right leg, and the ball leaves to the right.
TEST(PaperExperiments, NetToTheRightGivesALateralKickWithTheRightLeg) {
  // The paper's Player kicks at once, towards the net; ours first walks round the ball to face a
  // net up to orbit_up_to_deg off, and close to the goal may aim a diagonal kick inside the gap
  // between the posts. With no orbit and every goal "far" (front_reach_m at its least), as a
  // parent would modulate them, it kicks towards the goal's centre: the paper's choice. (Left to
  // the gap, the choice 1 m from the goal is at the edge between diagonal and lateral, and
  // clang's build and gcc's took different sides.)
  tools::SimRunOptions options;
  options.on_cycle = [](Engine& engine, BehaviorLibrary&, double) {
    Component* player = engine.find("Player");
    player->set_input(player->input_index("orbit_up_to_deg"), 0);
    player->set_input(player->input_index("front_reach_m"), 0.5);
  };
  const PlayerRun run = run_traced(load_test_scenario("kick_net_right"), options);
  const KickChoice k = first_kick(run);
  EXPECT_LT(k.net_pan, -65) << "SearchNet saw the net to the right";
  EXPECT_EQ(k.player_kick, "kick_lateral_right");
  EXPECT_EQ(k.movement, "kick_lateral_right") << run.transitions_text();
  ASSERT_FALSE(k.kicks.empty()) << "the foot met the ball";
  EXPECT_EQ(k.kicks[0].j.value("leg", ""), "right");
  EXPECT_NEAR(k.kicks[0].j.value("direction_deg", 0.0), -90, 20) << "the ball leaves to the robot's right";
}

// The sky-blue net straight ahead, 2.7 m away: a front kick, straight ahead.
TEST(PaperExperiments, NetAheadGivesAFrontKick) {
  const PlayerRun run = run_traced(load_test_scenario("kick_net_ahead"));
  const KickChoice k = first_kick(run);
  EXPECT_LT(std::abs(k.net_pan), 25) << "SearchNet saw the net ahead";
  EXPECT_EQ(k.player_kick.rfind("kick_front_", 0), 0u) << k.player_kick;
  EXPECT_EQ(k.movement.rfind("kick_front_", 0), 0u) << k.movement << "\n" << run.transitions_text();
  ASSERT_FALSE(k.kicks.empty()) << "the foot met the ball";
  EXPECT_NEAR(k.kicks[0].j.value("direction_deg", 99.0), 0, 15) << "the ball leaves straight ahead";
}

// A push while approaching: the Player goes to Fallen, plays the get-up for the side it lies on,
// goes back to LookForBall and Approach, and the robot is upright and walking again.
void expect_push_fall_getup_resume(const std::string& scenario, const std::string& side, const std::string& getup) {
  const auto sc = load_test_scenario(scenario);
  const PlayerRun run = run_traced(sc);
  ASSERT_FALSE(run.trace.empty());
  const auto pushes = run.of("push");
  ASSERT_EQ(pushes.size(), 1u);
  const double t_push = pushes[0].t;
  ASSERT_EQ(run.at(t_push).player, "Approach") << "pushed while walking to the ball\n" << run.transitions_text();
  const auto falls = run.of("fall");
  ASSERT_EQ(falls.size(), 1u);
  EXPECT_EQ(falls[0].j.value("side", ""), side);
  const double t_fallen = run.transition("Player", "Approach", "Fallen", t_push);
  ASSERT_GE(t_fallen, t_push) << run.transitions_text();
  EXPECT_LT(t_fallen, t_push + 1.5);
  // The get-up played is the one for the side it lies on, and it succeeds.
  std::vector<std::string> getups;
  for (const auto& e : run.of("movement"))
    if (e.j.value("getting_up", false)) getups.push_back(e.j.value("name", ""));
  EXPECT_EQ(getups, std::vector<std::string>{getup});
  EXPECT_TRUE(run.of("getup_failed").empty());
  const auto up = run.of("getup");
  ASSERT_EQ(up.size(), 1u);
  EXPECT_EQ(up[0].j.value("name", ""), getup);
  // Play resumes: LookForBall after the get-up, then the ball is found and approached.
  const double t_resume = run.transition("Player", "Fallen", "LookForBall", t_fallen);
  ASSERT_GE(t_resume, up[0].t) << run.transitions_text();
  EXPECT_LT(t_resume, up[0].t + 0.5);
  for (const auto& s : run.trace)
    if (s.t > t_fallen + 1e-3 && s.t < t_resume - 1e-3) {
      EXPECT_EQ(s.player, "Fallen") << "t=" << s.t;
    }
  const double t_approach = run.transition("Player", "LookForBall", "Approach", t_resume);
  ASSERT_GT(t_approach, t_resume) << run.transitions_text();
  EXPECT_EQ(run.result.falls, 1);
  for (const auto& s : run.trace)
    if (s.t >= t_resume) {
      EXPECT_TRUE(s.upright) << "t=" << s.t;
    }
  // Walks to the ball again (it has not been kicked yet: it lies where the scenario put it).
  double t_next = run.trace.back().t;
  for (const auto& e : run.log)
    if (e.type == "transition" && e.t > t_approach && e.j.value("component", "") == "Player") {
      t_next = e.t;
      break;
    }
  const Eigen::Vector2d ball = sc.ball;
  EXPECT_LT(distance(run.at(t_next).pose, ball), distance(run.at(t_approach).pose, ball) - 0.2)
      << "walks to the ball again";
  EXPECT_TRUE(run.of("kick").empty() || run.of("kick")[0].t > t_next);
  // Exactly one Fallen episode, and the Player never restarted.
  EXPECT_EQ(std::count_if(run.result.transitions.begin(), run.result.transitions.end(),
                          [](const std::string& t) { return t.find("-> Fallen") != std::string::npos; }),
            1)
      << run.transitions_text();
  EXPECT_EQ(run.transition("Player", "", "LookForBall", 0.001), -1);
}

TEST(PaperExperiments, PushOnTheFrontFallenGetupFrontPlayResumes) {
  expect_push_fall_getup_resume("push_getup", "front", "getup_front");
}

TEST(PaperExperiments, PushOnTheBackFallenGetupBackPlayResumes) {
  expect_push_fall_getup_resume("push_getup_back", "back", "getup_back");
}

}  // namespace
}  // namespace activa::test
