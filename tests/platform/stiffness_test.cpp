// Stiffness per joint (paper 6.3: a joint turned off is moved by hand and its position read
// back): in the simulator a limp joint follows no movement and goes where the hand puts it; a
// softer one follows slower; a stiff one resists the hand.
#include <gtest/gtest.h>

#include "sim_fixture.hpp"
#include "tests/support/fake_robot.hpp"

namespace activa::platform {
namespace {
using namespace testing;

JointSequence knee_to(double deg) {
  JointSequence s;
  s.name = "knee";
  s.joints = {"RKneePitch"};
  s.angles = {{deg * kDeg}};
  s.times = {{0.5}};
  return s;
}

TEST(Stiffness, ALimpJointFollowsNoMovementAndGoesWhereTheHandPutsIt) {
  auto sim = make_sim();
  auto& r = sim->robot();
  EXPECT_EQ(r.stiffness("RKneePitch"), 1.0);
  EXPECT_FALSE(r.move_by_hand("RKneePitch", 70 * kDeg)) << "a stiff joint resists the hand";
  ASSERT_TRUE(r.set_stiffness("RKneePitch", 0.0));
  EXPECT_TRUE(r.move_by_hand("RKneePitch", 70 * kDeg));
  EXPECT_NEAR(r.joint_angle("RKneePitch") / kDeg, 70, 1e-9) << "read back where it was put";
  r.play(knee_to(20));
  run(*sim, 1.0);
  EXPECT_NEAR(r.joint_angle("RKneePitch") / kDeg, 70, 1e-9) << "no motor moves it";
  EXPECT_TRUE(r.move_by_hand("RKneePitch", 500 * kDeg));
  EXPECT_NEAR(r.joint_angle("RKneePitch"), r.joint_range("RKneePitch").max, 1e-12) << "clamped to its range";
  EXPECT_FALSE(r.set_stiffness("Tail", 0.0));
  EXPECT_FALSE(r.move_by_hand("Tail", 0.0));

  ASSERT_TRUE(r.set_stiffness("RKneePitch", 1.0));
  r.play(knee_to(20));
  run(*sim, 1.0);
  EXPECT_NEAR(r.joint_angle("RKneePitch") / kDeg, 20, 0.5) << "stiff again, it follows";
}

TEST(Stiffness, ASofterJointFollowsSlower) {
  auto stiff = make_sim(), soft = make_sim();
  ASSERT_TRUE(soft->robot().set_stiffness("RKneePitch", 0.25));
  EXPECT_EQ(soft->robot().stiffness("RKneePitch"), 0.25);
  // 50 -> 120 deg in 0.5 s: the knee's 6.4 rad/s keeps up, a quarter of it (92 deg/s) does not.
  for (auto* s : {stiff.get(), soft.get()}) s->robot().play(knee_to(120));
  run(*stiff, 0.6);
  run(*soft, 0.6);
  EXPECT_NEAR(stiff->robot().joint_angle("RKneePitch") / kDeg, 120, 1.0);
  // At most a quarter of the knee's speed for 0.6 s: 55 deg on from 50; and it did move.
  const double soft_deg = soft->robot().joint_angle("RKneePitch") / kDeg;
  EXPECT_LT(soft_deg, 50 + 0.6 * 0.25 * 6.40 / kDeg + 0.5);
  EXPECT_GT(soft_deg, 70);
}

TEST(Stiffness, ABackendThatCannotChangeItSaysSo) {
  activa::test::FakeRobot fake;
  EXPECT_FALSE(fake.set_stiffness("RKneePitch", 0.0));
  EXPECT_EQ(fake.stiffness("RKneePitch"), 1.0);
}

}  // namespace
}  // namespace activa::platform
