// The walk engine: speed limits, acceleration, stop, and the seeded execution noise.
#include <gtest/gtest.h>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

std::unique_ptr<sim::Simulator> quiet_walker() {
  SimSetup s = default_setup();
  s.robot.walk.noise_relative = 0.0;
  s.robot.walk.noise_turn_drift = 0.0;
  s.sim.noise_sigma = 0.0;
  auto sim = std::make_unique<sim::Simulator>(s, 1);
  sim->robot().set_pose(Eigen::Vector3d(-2, 0, 0));
  sim->world().place_ball(Eigen::Vector2d(2.5, 1.5), Eigen::Vector2d::Zero());
  return sim;
}

TEST(Walk, LimitsAreTheConfiguredMaxima) {
  auto sim = make_sim();
  const WalkLimits l = sim->robot().walk_limits();
  EXPECT_DOUBLE_EQ(l.max_forward, 0.10);
  EXPECT_DOUBLE_EQ(l.max_sideways, 0.05);
  EXPECT_DOUBLE_EQ(l.max_turn, 0.50);
}

TEST(Walk, ForwardSpeedSaturatesAtMaxAndCommandsAreClamped) {
  auto sim = quiet_walker();
  auto& r = sim->robot();
  r.walk(WalkCommand{3.0, 0.0, 0.0});  // clamped to 1
  EXPECT_FALSE(r.walking() && r.body_velocity().norm() > 0);
  run(*sim, 2.0);
  EXPECT_TRUE(r.walking());
  EXPECT_NEAR(r.body_velocity().x(), 0.10, 1e-12);
  const double x0 = r.body().pose.x();
  run(*sim, 5.0);
  EXPECT_NEAR(r.body().pose.x() - x0, 0.5, 1e-6);
}

TEST(Walk, AccelerationIsLimited) {
  auto sim = quiet_walker();
  auto& r = sim->robot();
  r.walk(WalkCommand{1.0, 0.0, 0.0});
  run(*sim, 0.2);
  EXPECT_NEAR(r.body_velocity().x(), 0.25 * 0.2, 1e-9);  // max_accel_forward 0.25 m/s^2
}

TEST(Walk, SidewaysAndTurnLimits) {
  auto sim = quiet_walker();
  auto& r = sim->robot();
  r.walk(WalkCommand{0.0, -1.0, 1.0});
  run(*sim, 3.0);
  EXPECT_NEAR(r.body_velocity().y(), -0.05, 1e-12);
  EXPECT_NEAR(r.body_velocity().z(), 0.50, 1e-12);
}

TEST(Walk, StopDeceleratesToRest) {
  auto sim = quiet_walker();
  auto& r = sim->robot();
  r.walk(WalkCommand{1.0, 0.0, 0.0});
  run(*sim, 2.0);
  r.stop_walk();
  run(*sim, 1.0);
  EXPECT_FALSE(r.walking());
  EXPECT_EQ(r.body_velocity().norm(), 0.0);
}

TEST(Walk, NoiseMakesTheBodyDeviateDeterministically) {
  auto a = make_sim(5), b = make_sim(5), c = make_sim(6);
  for (auto* s : {a.get(), b.get(), c.get()}) {
    s->robot().set_pose(Eigen::Vector3d(-2, 0, 0));
    s->world().place_ball(Eigen::Vector2d(2.5, 1.5), Eigen::Vector2d::Zero());
    s->robot().walk(WalkCommand{1.0, 0.0, 0.0});
    run(*s, 10.0);
  }
  EXPECT_EQ(a->robot().body().pose, b->robot().body().pose);
  EXPECT_NE(a->robot().body().pose, c->robot().body().pose);
  // Noisy, but still about 0.1 m/s.
  EXPECT_NEAR(a->robot().body().pose.x() + 2.0, 0.96, 0.15);
}

TEST(Walk, PlayingAMovementStopsTheWalk) {
  auto sim = quiet_walker();
  auto& r = sim->robot();
  r.walk(WalkCommand{1.0, 0.0, 0.0});
  run(*sim, 1.0);
  r.play(motion("kick_front_right.mov", sim->setup().robot));
  EXPECT_FALSE(r.walking());
  const double x = r.body().pose.x();
  run(*sim, 0.5);
  EXPECT_DOUBLE_EQ(r.body().pose.x(), x);
}

}  // namespace
}  // namespace activa::platform
