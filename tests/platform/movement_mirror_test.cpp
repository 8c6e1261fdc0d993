// Mirroring a movement between the legs (paper 6.3): the Nao's naming and sign conventions,
// checked against its joint table; mirroring twice gives the original; and in the simulator the
// mirrored kick sends the ball to the mirrored side.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "platform/movement_mirror.hpp"
#include "platform/movement_read.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

TEST(MovementMirror, JointNamesSwapSidesAndCentralJointsStay) {
  EXPECT_EQ(mirrored_joint("LHipRoll"), "RHipRoll");
  EXPECT_EQ(mirrored_joint("RShoulderPitch"), "LShoulderPitch");
  EXPECT_EQ(mirrored_joint("HeadYaw"), "HeadYaw");
  EXPECT_EQ(mirrored_joint("L"), "L");
  EXPECT_EQ(mirrored_name("kick_front_right"), "kick_front_left");
  EXPECT_EQ(mirrored_name("kick_lateral_left"), "kick_lateral_right");
  EXPECT_EQ(mirrored_name("getup_front"), "getup_front_mirrored");
  EXPECT_EQ(mirrored_name("getup_front_mirrored"), "getup_front");
}

// The convention is what the robot's own limits say: the mirrored joint's range is the range
// multiplied by the sign (rolls and yaws negated, pitches and the shared HipYawPitch kept).
TEST(MovementMirror, TheSignConventionMatchesTheNaosJointLimits) {
  const RobotConfig cfg = default_setup().robot;
  for (const auto& [joint, range] : cfg.joints) {
    const std::string other = mirrored_joint(joint);
    ASSERT_TRUE(cfg.joints.count(other)) << joint << " -> " << other;
    const JointRange& m = cfg.joints.at(other);
    const double s = mirror_sign(joint);
    EXPECT_NEAR(std::min(s * range.min, s * range.max), m.min, 1e-9) << joint;
    EXPECT_NEAR(std::max(s * range.min, s * range.max), m.max, 1e-9) << joint;
    EXPECT_EQ(mirror_sign(other), s) << joint;
  }
  EXPECT_EQ(mirror_sign("LHipYawPitch"), 1.0);
  EXPECT_EQ(mirror_sign("HeadYaw"), -1.0);
  EXPECT_EQ(mirror_sign("LAnkleRoll"), -1.0);
  EXPECT_EQ(mirror_sign("RKneePitch"), 1.0);
}

TEST(MovementMirror, MirroringTwiceGivesTheOriginalForEveryShippedMovement) {
  const RobotConfig cfg = default_setup().robot;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(motions_dir())) {
    if (e.path().extension() != ".mov") continue;
    const JointSequence s = motion(e.path().filename().string(), cfg);
    const JointSequence once = mirrored(s), twice = mirrored(once);
    EXPECT_EQ(twice.name, s.name);
    EXPECT_EQ(twice.joints, s.joints);
    EXPECT_EQ(twice.angles, s.angles) << s.name;  // exactly: negation loses nothing
    EXPECT_EQ(twice.times, s.times);
    EXPECT_NE(once.joints, s.joints) << s.name << " uses joints of one side at least";
    ++n;
  }
  EXPECT_EQ(n, 12);  // six kicks, two get-ups, the keeper's four blocks
}

// The shipped left kicks were made as mirrors of the right ones: for the diagonal and lateral
// kicks the convention gives them back joint for joint. (The front kicks' arm swings differ:
// kick_front_left swings its arms in another order, a choice of whoever wrote it.)
TEST(MovementMirror, TheShippedDiagonalAndLateralLeftKicksAreTheMirrorsOfTheRightOnes) {
  const RobotConfig cfg = default_setup().robot;
  for (const char* kick : {"diagonal", "lateral"}) {
    const JointSequence m = mirrored(motion(std::string("kick_") + kick + "_right.mov", cfg));
    const JointSequence left = motion(std::string("kick_") + kick + "_left.mov", cfg);
    EXPECT_EQ(m.name, left.name);
    ASSERT_EQ(m.joints.size(), left.joints.size()) << kick;
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      const auto k = static_cast<std::size_t>(std::find(left.joints.begin(), left.joints.end(), m.joints[j]) - left.joints.begin());
      ASSERT_LT(k, left.joints.size()) << kick << ": " << m.joints[j];
      ASSERT_EQ(m.angles[j].size(), left.angles[k].size()) << m.joints[j];
      for (std::size_t i = 0; i < m.angles[j].size(); ++i) EXPECT_NEAR(m.angles[j][i], left.angles[k][i], 1e-12) << m.joints[j];
      EXPECT_EQ(m.times[j], left.times[k]) << m.joints[j];
    }
  }
}

TEST(MovementMirror, TheMirrorOfAValidMovementIsValid) {
  const RobotConfig cfg = default_setup().robot;
  const JointSequence m = mirrored(motion("kick_lateral_right.mov", cfg));
  const MovementRead r = read_movement(format_movement(m), "m.mov", cfg.joints);
  EXPECT_TRUE(r.ok()) << to_text(r.diagnostics);
  EXPECT_EQ(format_movement(m).find("-0.0"), std::string::npos) << "no negative zeros in the file";
}

struct Kicked {
  double direction_deg = 0, distance = 0;
};

// As tests/platform/kick_test.cpp: robot at the origin facing +x, the ball at (bx, by).
Kicked kick(const JointSequence& seq, double bx, double by) {
  auto sim = make_sim();
  sim->robot().set_pose(Eigen::Vector3d(0, 0, 0));
  sim->world().place_ball(Eigen::Vector2d(bx, by), Eigen::Vector2d::Zero());
  run(*sim, 0.1);
  const Eigen::Vector2d start = sim->world().ball().pos;
  sim->robot().play(seq);
  run(*sim, 6.0);
  const Eigen::Vector2d d = sim->world().ball().pos - start;
  return {std::atan2(d.y(), d.x()) / kDeg, d.norm()};
}

TEST(MovementMirror, TheMirroredKickSendsTheBallToTheMirroredSide) {
  const RobotConfig cfg = default_setup().robot;
  // Ball positions of tests/platform/kick_test.cpp.
  const struct {
    const char* file;
    double bx, by;
  } kicks[] = {{"kick_diagonal_right.mov", 0.14, -0.12}, {"kick_lateral_right.mov", 0.10, -0.12}};
  for (const auto& [file, bx, by] : kicks) {
    const JointSequence right = motion(file, cfg);
    const Kicked a = kick(right, bx, by);
    const Kicked b = kick(mirrored(right), bx, -by);
    ASSERT_GT(a.distance, 0.3) << file << " kicks";
    EXPECT_LT(a.direction_deg, -20) << file << " to the right";
    EXPECT_NEAR(b.direction_deg, -a.direction_deg, 1.0) << file;
    EXPECT_NEAR(b.distance, a.distance, 0.02 * a.distance) << file;
  }
}

}  // namespace
}  // namespace activa::platform
