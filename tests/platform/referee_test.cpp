// The simulator's referee: nothing unless its rules are on; a kick-off from the centre spot after
// a goal; a throw-in once a ball that went out has stopped, logged as the world's event.
#include <gtest/gtest.h>

#include <sstream>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

std::unique_ptr<sim::Simulator> empty_field() {
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(0, -1.9, 0));  // out of the ball's way
  return sim;
}

TEST(Referee, IsOffUntilTold) {
  auto sim = empty_field();
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(2.0, 1.2), Eigen::Vector2d(3.0, 0));  // wide of the goal, out
  run(*sim, 4.0);
  EXPECT_TRUE(w.ball().out);
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  EXPECT_EQ(sim->referee().throw_ins(), 0);
  EXPECT_GT(w.ball().pos.x(), 3.0) << "left where it stopped";
}

TEST(Referee, KickoffFromTheCentreSpotAfterEachGoal) {
  auto sim = empty_field();
  sim->referee().set_rules({.kickoff_after_goal = true, .throw_in = false});
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(2.0, 0.2), Eigen::Vector2d(2.5, 0));
  run(*sim, 3.0);
  ASSERT_EQ(w.goals().size(), 1u);
  EXPECT_EQ(sim->referee().kickoffs(), 1);
  EXPECT_EQ(w.ball().pos, Eigen::Vector2d(0, 0));
  EXPECT_EQ(w.ball().vel.norm(), 0.0);
  // The kick-off re-armed goal counting: the next goal counts too.
  w.place_ball(Eigen::Vector2d(-2.0, -0.3), Eigen::Vector2d(-2.5, 0));
  run(*sim, 3.0);
  ASSERT_EQ(w.goals().size(), 2u);
  EXPECT_EQ(sim->referee().kickoffs(), 2);
  EXPECT_EQ(w.ball().pos, Eigen::Vector2d(0, 0));
}

TEST(Referee, ThrowInOnceTheBallHasStopped) {
  auto sim = empty_field();
  std::ostringstream out;
  EventLog log(out);
  sim->set_event_log(&log);
  sim->referee().set_rules({.kickoff_after_goal = false, .throw_in = true});
  sim::World& w = sim->world();
  w.place_ball(Eigen::Vector2d(2.0, 1.2), Eigen::Vector2d(3.0, 0));
  run(*sim, 0.5);
  EXPECT_EQ(sim->referee().throw_ins(), 0) << "not while it rolls";
  run(*sim, 3.5);
  ASSERT_EQ(sim->referee().throw_ins(), 1);
  EXPECT_TRUE(w.goals().empty());
  // 0.3 m inside the goal line it crossed, then 1 m back; its y was inside the side lines.
  EXPECT_NEAR(w.ball().pos.x(), 3.0 - 0.3 - 1.0, 1e-9);
  EXPECT_NEAR(w.ball().pos.y(), 1.2, 1e-9);
  EXPECT_FALSE(w.ball().out);
  EXPECT_NE(out.str().find(R"("type":"throw_in")"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace activa::platform
