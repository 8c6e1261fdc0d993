// Ball physics: friction, posts, goals, leaving the field.
#include <gtest/gtest.h>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

// A world without our robot in the way.
std::unique_ptr<sim::Simulator> empty_field() {
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(0, -1.9, 0));
  return sim;
}

TEST(Ball, FrictionStopsIt) {
  auto sim = empty_field();
  sim->world().place_ball(Eigen::Vector2d(-2, 0.5), Eigen::Vector2d(1.0, 0));
  run(*sim, 1.0);
  const double v1 = sim->world().ball().vel.norm();
  EXPECT_LT(v1, 1.0);
  EXPECT_GT(v1, 0.0);
  run(*sim, 10.0);
  EXPECT_EQ(sim->world().ball().vel.norm(), 0.0);
  // v^2 / 2a with damping: a bit under 1 m for a = 0.5 m/s^2.
  const double d = sim->world().ball().pos.x() + 2;
  EXPECT_GT(d, 0.6);
  EXPECT_LT(d, 1.0);
  const Eigen::Vector2d rest = sim->world().ball().pos;
  run(*sim, 1.0);
  EXPECT_EQ(sim->world().ball().pos, rest);
}

TEST(Ball, BouncesOffAPost) {
  auto sim = empty_field();
  const double post_y = 0.7 + 0.05;
  sim->world().place_ball(Eigen::Vector2d(2.5, post_y), Eigen::Vector2d(2.0, 0));
  run(*sim, 0.6);
  EXPECT_LT(sim->world().ball().vel.x(), 0.0);  // came back
  EXPECT_LT(sim->world().ball().pos.x(), 3.0 - 0.05 - 0.0325 + 1e-9);
  EXPECT_TRUE(sim->world().goals().empty());
}

TEST(Ball, GoalIsCountedOnce) {
  auto sim = empty_field();
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(2.0, 0.2), Eigen::Vector2d(2.5, 0));
  run(*sim, 3.0);  // into the net, bounces about at its back
  ASSERT_EQ(w.goals().size(), 1u);
  EXPECT_EQ(w.goals()[0].goal, GoalColour::SkyBlue);
  EXPECT_EQ(w.goals()[0].side, 1);
  EXPECT_GT(w.ball().pos.x(), 3.0);
  EXPECT_LT(w.ball().pos.x(), 3.4);  // the goal's back stops it
  // A new ball, a new goal; the other way, the yellow one.
  w.place_ball(Eigen::Vector2d(-2.0, -0.3), Eigen::Vector2d(-2.5, 0));
  run(*sim, 3.0);
  ASSERT_EQ(w.goals().size(), 2u);
  EXPECT_EQ(w.goals()[1].goal, GoalColour::Yellow);
}

TEST(Ball, NotAGoalUntilFullyOverTheLine) {
  auto sim = empty_field();
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(3.04, 0.0), Eigen::Vector2d::Zero());
  run(*sim, 0.1);
  EXPECT_TRUE(w.goals().empty());
  w.place_ball(Eigen::Vector2d(3.06, 0.0), Eigen::Vector2d::Zero());
  run(*sim, 0.1);
  EXPECT_EQ(w.goals().size(), 1u);
}

TEST(Ball, WideShotIsOutNotAGoalAndStopsAtTheCarpetEdge) {
  auto sim = empty_field();
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(2.0, 1.2), Eigen::Vector2d(3.0, 0));
  run(*sim, 4.0);
  EXPECT_TRUE(w.goals().empty());
  EXPECT_TRUE(w.ball().out);
  EXPECT_TRUE(w.ball().off_carpet);
  EXPECT_NEAR(w.ball().pos.x(), 3.0 + 0.7 - 0.0325, 1e-9);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
}

TEST(Ball, BouncesOffARobot) {
  auto sim = empty_field();
  sim->add_robot(Eigen::Vector3d(1.0, 0.0, 0.0), sim::Team::Blue);
  sim->world().place_ball(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 0));
  run(*sim, 2.0);
  EXPECT_LT(sim->world().ball().pos.x(), 1.0 - 0.1 - 0.0325 + 1e-9);
  EXPECT_LE(sim->world().ball().vel.x(), 0.0);
}

}  // namespace
}  // namespace activa::platform
