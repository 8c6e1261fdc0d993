// Falls: a push makes the robot lie; only the get-up for that side stands it up again.
#include <gtest/gtest.h>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

void push(sim::Simulator& sim, bool front) {
  ScenarioEvent e;
  e.kind = ScenarioEvent::Kind::Push;
  e.fall_front = front;
  sim.apply(e);
}

TEST(Fall, PushMakesTheRobotLieAndStopsTheWalk) {
  auto sim = make_sim();
  auto& r = sim->robot();
  r.walk(WalkCommand{1.0, 0, 0});
  run(*sim, 1.0);
  push(*sim, true);
  run(*sim, 1.0);
  EXPECT_EQ(r.stance(), sim::Stance::Lying);
  EXPECT_NEAR(r.torso_angles().y(), std::numbers::pi / 2, 1e-9);
  EXPECT_FALSE(r.walking());
  const Eigen::Vector3d p = r.body().pose;
  r.walk(WalkCommand{1.0, 0, 0});
  run(*sim, 1.0);
  EXPECT_EQ(r.body().pose, p);
  EXPECT_TRUE(r.body().fallen);
}

TEST(Fall, FrontGetUpRaisesFromTheFrontOnly) {
  auto sim = make_sim();
  auto& r = sim->robot();
  push(*sim, true);
  run(*sim, 1.0);
  // The wrong side's get-up plays but leaves the robot lying.
  r.play(motion("getup_back.mov", sim->setup().robot));
  run(*sim, 5.0);
  EXPECT_TRUE(r.movement().done);
  EXPECT_EQ(r.stance(), sim::Stance::Lying);
  // So does a kick.
  r.play(motion("kick_front_left.mov", sim->setup().robot));
  run(*sim, 3.0);
  EXPECT_EQ(r.stance(), sim::Stance::Lying);
  r.play(motion("getup_front.mov", sim->setup().robot));
  run(*sim, 1.0);
  EXPECT_EQ(r.stance(), sim::Stance::GettingUp);
  EXPECT_FALSE(r.walking());
  run(*sim, 4.0);
  EXPECT_TRUE(r.movement().done);
  EXPECT_EQ(r.stance(), sim::Stance::Upright);
  EXPECT_NEAR(r.torso_angles().y(), 0.0, 1e-12);
  // And walks again.
  r.walk(WalkCommand{1.0, 0, 0});
  run(*sim, 1.0);
  EXPECT_TRUE(r.walking());
}

TEST(Fall, BackGetUpRaisesFromTheBack) {
  auto sim = make_sim();
  auto& r = sim->robot();
  push(*sim, false);
  run(*sim, 1.0);
  EXPECT_NEAR(r.torso_angles().y(), -std::numbers::pi / 2, 1e-9);
  r.play(motion("getup_front.mov", sim->setup().robot));
  run(*sim, 5.0);
  EXPECT_EQ(r.stance(), sim::Stance::Lying);
  r.play(motion("getup_back.mov", sim->setup().robot));
  run(*sim, 5.0);
  EXPECT_EQ(r.stance(), sim::Stance::Upright);
}

TEST(Fall, RunningHardIntoARobotFalls) {
  SimSetup s = default_setup();
  s.robot.fall.collision_speed = 0.05;  // our walk is slow; make a collision count
  s.robot.walk.noise_relative = 0.0;
  sim::Simulator sim(s, 1);
  sim.robot().set_pose(Eigen::Vector3d(0, 0, 0));
  sim.world().place_ball(Eigen::Vector2d(-2, -1), Eigen::Vector2d::Zero());
  sim.add_robot(Eigen::Vector3d(0.6, 0, 0), sim::Team::Blue);
  sim.robot().walk(WalkCommand{1.0, 0, 0});
  run(sim, 8.0);
  EXPECT_NE(sim.robot().stance(), sim::Stance::Upright);
  EXPECT_LT(sim.robot().body().pose.x(), 0.6 - 0.2 + 0.01);  // stopped at the contact
}

TEST(Fall, MovementProgressAndDone) {
  auto sim = make_sim();
  auto& r = sim->robot();
  const JointSequence k = motion("kick_front_right.mov", sim->setup().robot);
  r.play(k);
  const std::uint64_t id = r.movement().id;
  EXPECT_TRUE(r.movement().playing);
  run(*sim, k.duration() / 2);
  EXPECT_NEAR(r.movement().progress, 0.5, 0.01);
  EXPECT_FALSE(r.movement().done);
  run(*sim, k.duration() / 2 + 0.05);
  EXPECT_TRUE(r.movement().done);
  EXPECT_FALSE(r.movement().playing);
  EXPECT_EQ(r.movement().id, id);
  // Joints end where the file says.
  EXPECT_NEAR(r.joint_angle("RHipPitch"), -25 * kDeg, 1e-6);
}

}  // namespace
}  // namespace activa::platform
