// A movement as steps (paper 6.3): the distinct keyframe times, and cutting it at a step.
#include <gtest/gtest.h>

#include "platform/movement_read.hpp"
#include "platform/movement_steps.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

// Two joints: HeadYaw at 0.5 and 1.0 s, HeadPitch at 0.8 and 1.0 s: three steps.
JointSequence look() {
  const MovementRead r = read_movement("look\nHeadYaw HeadPitch\n10 20\n-5 5\n0.5 1.0\n0.8 1.0\n", "look.mov",
                                       default_setup().robot.joints);
  EXPECT_TRUE(r.ok()) << to_text(r.diagnostics);
  return r.ok() ? *r.sequence : JointSequence{};
}

TEST(MovementSteps, TheStepsAreTheDistinctKeyframeTimes) {
  EXPECT_EQ(step_times(look()), (std::vector<double>{0.5, 0.8, 1.0}));
  EXPECT_EQ(step_times(motion("kick_front_right.mov", default_setup().robot)),
            (std::vector<double>{0.4, 0.5, 0.8, 0.97, 1.2, 1.4, 1.8, 2.0, 2.4}));
}

TEST(MovementSteps, UntilAStepKeepsEveryKeyframeUpToItsTime) {
  const JointSequence s = until_step(look(), 1);
  EXPECT_EQ(s.joints, (std::vector<std::string>{"HeadYaw", "HeadPitch"}));
  EXPECT_EQ(s.times, (std::vector<std::vector<double>>{{0.5}, {0.8}}));
  EXPECT_DOUBLE_EQ(s.duration(), 0.8);
  const JointSequence first = until_step(look(), 0);
  EXPECT_EQ(first.joints, (std::vector<std::string>{"HeadYaw"})) << "a joint without a keyframe yet is left out";
}

TEST(MovementSteps, OneStepIsItsJointsReachedInItsDuration) {
  const JointSequence s = only_step(look(), 2);
  EXPECT_EQ(s.joints, (std::vector<std::string>{"HeadYaw", "HeadPitch"}));
  ASSERT_EQ(s.times.size(), 2u);
  EXPECT_NEAR(s.times[0][0], 0.2, 1e-12);  // step 3 lasts 1.0 - 0.8 s
  EXPECT_NEAR(s.angles[1][0], 5 * kDeg, 1e-12);
  const JointSequence second = only_step(look(), 1);
  EXPECT_EQ(second.joints, (std::vector<std::string>{"HeadPitch"}));
  EXPECT_NEAR(second.times[0][0], 0.3, 1e-12);
}

}  // namespace
}  // namespace activa::platform
