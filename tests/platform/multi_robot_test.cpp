// Several playing robots in one world: each has its own cameras that render the others in their
// team colours, steps on its own, and pushes the others it walks into (hard enough: they fall).
#include <gtest/gtest.h>

#include "platform/yuv.hpp"
#include "sim_fixture.hpp"

namespace activa::platform::testing {
namespace {

// Pixels of the frame within a few levels of a colour's U and V (the team band).
int pixels_of(const Frame& f, Rgb colour) {
  const Yuv c = rgb_to_yuv(colour);
  int n = 0;
  for (int i = 0; i + 3 < static_cast<int>(f.yuyv.size()); i += 4) {
    const int u = f.yuyv[static_cast<std::size_t>(i) + 1], v = f.yuyv[static_cast<std::size_t>(i) + 3];
    if (std::abs(u - c.u) < 6 && std::abs(v - c.v) < 6) n += 2;
  }
  return n;
}

// Two robots 1.5 m apart facing each other, the top camera level.
std::unique_ptr<sim::Simulator> facing_pair(bool second_plays = true) {
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(-1.0, 0.0, 0.0));
  sim->robot().set_head_angles(0.0, 0.1);
  if (second_plays) {
    const std::size_t b = sim->add_player(Eigen::Vector3d(0.5, 0.0, std::numbers::pi), sim::Team::Blue, 7);
    sim->robot(b).set_head_angles(0.0, 0.1);
    sim->robot(b).select_camera(CameraId::Top);
  }
  sim->robot().select_camera(CameraId::Top);
  return sim;
}

TEST(MultiRobot, EachRobotSeesTheOtherInItsTeamColour) {
  auto sim = facing_pair();
  ASSERT_EQ(sim->robot_count(), 2u);
  run(*sim, 0.5);
  const SimParams& p = sim->setup().sim;
  const Frame* red_view = sim->robot(0).latest_frame();
  const Frame* blue_view = sim->robot(1).latest_frame();
  ASSERT_TRUE(red_view && blue_view);
  EXPECT_GT(pixels_of(*red_view, p.colours.team_blue), 50);  // the red robot sees the blue one
  EXPECT_EQ(pixels_of(*red_view, p.colours.team_red), 0);    // and not itself
  EXPECT_GT(pixels_of(*blue_view, p.colours.team_red), 50);
  EXPECT_EQ(pixels_of(*blue_view, p.colours.team_blue), 0);
  // Alone on the field the same view has no blue robot in it.
  auto alone = facing_pair(false);
  run(*alone, 0.5);
  EXPECT_EQ(pixels_of(*alone->robot().latest_frame(), p.colours.team_blue), 0);
}

TEST(MultiRobot, RobotsStepOnTheirOwn) {
  auto sim = facing_pair();
  sim->robot(1).set_pose(Eigen::Vector3d(1.5, 1.0, 0.0));
  sim->robot(0).walk(WalkCommand{1.0, 0.0, 0.0});
  run(*sim, 3.0);
  EXPECT_GT(sim->robot(0).body().pose.x(), -0.9);  // walked
  EXPECT_DOUBLE_EQ(sim->robot(1).body().pose.x(), 1.5);  // stood
  EXPECT_NE(sim->robot(0).latest_frame()->seq, 0u);
  EXPECT_NE(sim->robot(1).latest_frame()->seq, 0u);
}

// Robot 0 walks straight into robot 1, which stands side on 0.5 m ahead.
struct Push {
  double moved;  // how far robot 1 was pushed
  sim::Stance stance;
};
Push walk_into(double max_forward) {
  SimSetup s = default_setup();
  s.sim.noise_sigma = 0.0;
  s.robot.walk.limits.max_forward = max_forward;
  s.robot.walk.max_accel_forward = 10.0;
  s.robot.walk.noise_relative = 0.0;
  s.robot.walk.noise_turn_drift = 0.0;
  sim::Simulator sim(s, 1);
  sim.robot().set_pose(Eigen::Vector3d(-0.5, 0.0, 0.0));
  const std::size_t b = sim.add_player(Eigen::Vector3d(0.0, 0.0, std::numbers::pi / 2), sim::Team::Blue, 2);
  sim.robot(0).walk(WalkCommand{1.0, 0.0, 0.0});
  run(sim, 0.5 / max_forward + 1.0);
  return {sim.robot(b).body().pose.x(), sim.robot(b).stance()};
}

TEST(MultiRobot, WalkingIntoARobotPushesItAndAHardPushMakesItFall) {
  const Push slow = walk_into(0.1);  // the Nao's walk
  EXPECT_GT(slow.moved, 0.05);
  EXPECT_EQ(slow.stance, sim::Stance::Upright);
  const Push hard = walk_into(0.6);  // faster than the collision speed
  EXPECT_NE(hard.stance, sim::Stance::Upright);
}

TEST(MultiRobot, APassiveRobotStaysPut) {
  // add_robot's bodies are obstacles, as before: walking into one does not move it.
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(-0.5, 0.0, 0.0));
  const std::size_t b = sim->add_robot(Eigen::Vector3d(0.0, 0.0, 0.0), sim::Team::Blue);
  sim->robot().walk(WalkCommand{1.0, 0.0, 0.0});
  run(*sim, 6.0);
  EXPECT_DOUBLE_EQ(sim->world().bodies()[b].pose.x(), 0.0);
  EXPECT_LT(sim->robot().body().pose.x(), -0.15);
}

TEST(MultiRobot, AThrowInGoesTowardsTheOwnGoalOfTheTeamThatPutTheBallOut) {
  auto sim = facing_pair();
  sim->referee().set_rules({false, true});
  const double out_y = sim->world().field().half_width() + 0.2;
  auto throw_in_x = [&](std::size_t robot) {
    sim->world().place_ball(Eigen::Vector2d(0.5, out_y), Eigen::Vector2d::Zero());
    sim->world().touch_ball(sim->robot(robot).body_index());
    sim->referee().officiate(sim->world());
    return sim->world().ball().pos.x();
  };
  EXPECT_DOUBLE_EQ(throw_in_x(0), -0.5);  // red defends -x
  EXPECT_DOUBLE_EQ(throw_in_x(1), 1.5);   // blue defends +x
}

}  // namespace
}  // namespace activa::platform::testing
