// Body, GoStraight, Turn (paper 5.2.1): Body never runs GoStraight and Turn together, v has
// priority, v = w = 0 stops the walk; the children command the platform's walk.
#include <gtest/gtest.h>

#include <random>

#include "tests/primitives/fixture.hpp"
#include "tests/support/fake_robot.hpp"

namespace activa::test {
namespace {

struct BodyRig : ::testing::Test {
  FakeRobot robot;
  Rig rig{robot, {"Body", "GoStraight", "Turn"}};
  Component& body = rig.c("Body");
  Component& straight = rig.c("GoStraight");
  Component& turn = rig.c("Turn");
};

TEST_F(BodyRig, NeverRunsGoStraightAndTurnTogether) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> magnitude(0.05, 1);  // clear of the dead band
  std::bernoulli_distribution negative(0.5);
  auto speed = [&](std::mt19937& r) { return negative(r) ? -magnitude(r) : magnitude(r); };
  std::uniform_int_distribution<int> kind(0, 3);
  rig.engine.activate(body);
  int straight_cycles = 0, turn_cycles = 0, stopped_cycles = 0;
  for (int change = 0; change < 400; ++change) {
    // Zero, either, or both; both often, since that is where the priority matters.
    const int k = kind(rng);
    const double v = (k & 1) ? speed(rng) : 0.0;
    const double w = (k & 2) ? speed(rng) : 0.0;
    rig.in("Body", "v", v);
    rig.in("Body", "w", w);
    for (int i = 0; i < 10; ++i) {  // Body runs at 10 Hz: one of its steps per change
      rig.cycle();
      ASSERT_FALSE(straight.active() && turn.active()) << "cycle " << rig.engine.cycles();
      if (v != 0) {
        ASSERT_TRUE(straight.active());
        EXPECT_DOUBLE_EQ(robot.walk_cmd.forward, v);
        EXPECT_DOUBLE_EQ(robot.walk_cmd.turn, 0);
        EXPECT_EQ(rig.out_choice("Body", "moving"), "straight");
        ++straight_cycles;
      } else if (w != 0) {
        ASSERT_TRUE(turn.active());
        EXPECT_DOUBLE_EQ(robot.walk_cmd.forward, 0);
        EXPECT_DOUBLE_EQ(robot.walk_cmd.turn, w);
        EXPECT_EQ(rig.out_choice("Body", "moving"), "turning");
        ++turn_cycles;
      } else {
        ASSERT_FALSE(straight.active() || turn.active());
        EXPECT_FALSE(robot.walking());
        EXPECT_EQ(rig.out_choice("Body", "moving"), "stopped");
        ++stopped_cycles;
      }
    }
  }
  EXPECT_GT(straight_cycles, 1000);
  EXPECT_GT(turn_cycles, 500);
  EXPECT_GT(stopped_cycles, 500);
}

TEST_F(BodyRig, ASwitchHandsOverWithinOneCycle) {
  rig.engine.activate(body);
  rig.in("Body", "v", 0.6);
  rig.cycle();
  EXPECT_TRUE(straight.active());
  const int stops = robot.stop_calls;
  rig.in("Body", "v", 0);
  rig.in("Body", "w", -0.4);
  for (int i = 0; i < 10; ++i) rig.cycle();
  EXPECT_TRUE(turn.active());
  EXPECT_FALSE(straight.active());
  EXPECT_EQ(robot.stop_calls, stops + 1);  // GoStraight's on_stop, then Turn walks in the same cycle
  EXPECT_TRUE(robot.walking());
  EXPECT_DOUBLE_EQ(robot.walk_cmd.turn, -0.4);
}

TEST_F(BodyRig, ReleasingBodyStopsTheWalkAndItsChildren) {
  rig.engine.activate(body);
  rig.in("Body", "w", 1);
  rig.cycle();
  EXPECT_TRUE(robot.walking());
  rig.engine.release(body);
  EXPECT_FALSE(turn.active());
  EXPECT_FALSE(robot.walking());
}

TEST_F(BodyRig, StartingWithZeroModulationsStopsTheWalk) {
  robot.is_walking = true;
  rig.engine.activate(body);
  rig.cycle();
  EXPECT_FALSE(robot.walking());
  EXPECT_EQ(rig.out_choice("Body", "moving"), "stopped");
}

TEST_F(BodyRig, ModulationsBelowTheDeadbandCountAsZero) {
  rig.engine.activate(body);
  rig.in("Body", "v", 0.005);
  rig.in("Body", "w", 0.5);
  rig.cycle();
  EXPECT_TRUE(turn.active());
  EXPECT_FALSE(straight.active());
}

TEST(Walk, GoStraightAndTurnCommandThePlatformWalk) {
  FakeRobot robot;
  Rig rig{robot, {"GoStraight", "Turn"}};
  rig.engine.activate("GoStraight");
  rig.in("GoStraight", "speed", -0.5);
  rig.in("GoStraight", "sideways", 0.25);
  rig.cycle();
  EXPECT_DOUBLE_EQ(robot.walk_cmd.forward, -0.5);
  EXPECT_DOUBLE_EQ(robot.walk_cmd.sideways, 0.25);
  EXPECT_DOUBLE_EQ(robot.walk_cmd.turn, 0);
  rig.engine.release(rig.c("GoStraight"));
  EXPECT_FALSE(robot.walking());
  rig.engine.activate("Turn");
  rig.in("Turn", "speed", 0.75);  // counter-clockwise, left
  rig.cycle();
  EXPECT_DOUBLE_EQ(robot.walk_cmd.turn, 0.75);
  EXPECT_DOUBLE_EQ(robot.walk_cmd.forward, 0);
  rig.engine.release(rig.c("Turn"));
  EXPECT_FALSE(robot.walking());
}

}  // namespace
}  // namespace activa::test
