// Head (paper 5.2.2): the velocity-mode PID settles without overshoot beyond a bound, in the
// sense FaceBall drives it, within the joint limits and without wind-up; position mode reaches
// its targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include "platform/angles.hpp"
#include "tests/primitives/fixture.hpp"
#include "tests/support/fake_robot.hpp"

namespace activa::test {
namespace {

constexpr double kDeg = platform::kRadiansPerDegree;

double approach(double x, double target, double step) {
  return x < target ? std::min(target, x + step) : std::max(target, x - step);
}

// FaceBall around Head on a fake robot whose head moves at its maximum speed towards the target,
// as the platform's does. The ball is at a direction (yaw, pitch) given as a function of time;
// each camera frame (30 Hz) gives its normalised image position, one frame late, as the error.
struct HeadLoop {
  FakeRobot robot;
  Rig rig{robot, {"Head"}};
  std::function<double(double)> ball_yaw = [](double) { return 0.0; };
  std::function<double(double)> ball_pitch = [](double) { return 0.0; };
  double seen_yaw = 0, seen_pitch = 0;  // head angles when the last frame was exposed
  long frame = -1;
  double max_yaw = -1e9, min_yaw = 1e9, max_pitch = -1e9, min_pitch = 1e9;  // of the targets

  HeadLoop() { rig.engine.activate("Head"); }

  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / 0.01));
    for (int i = 0; i < n; ++i) {
      const double t = rig.t();
      robot.now = t;
      if (const long f = std::lround(std::floor(t * 30.0 + 1e-9)); f != frame) {
        frame = f;
        // x = +1 at the image's right edge: a ball right of where the head looks (smaller yaw).
        const double x = std::tan(std::clamp(seen_yaw - ball_yaw(t), -1.4, 1.4)) / std::tan(robot.intr.hfov / 2);
        const double y = std::tan(std::clamp(ball_pitch(t) - seen_pitch, -1.4, 1.4)) / std::tan(robot.intr.vfov / 2);
        rig.in("Head", "pan", std::clamp(x, -1.0, 1.0));
        rig.in("Head", "tilt", std::clamp(y, -1.0, 1.0));
        seen_yaw = robot.head_state.yaw;
        seen_pitch = robot.head_state.pitch;
      }
      rig.cycle();
      max_yaw = std::max(max_yaw, robot.head_target_yaw);
      min_yaw = std::min(min_yaw, robot.head_target_yaw);
      max_pitch = std::max(max_pitch, robot.head_target_pitch);
      min_pitch = std::min(min_pitch, robot.head_target_pitch);
      auto& h = robot.head_state;
      h.yaw = std::clamp(approach(h.yaw, robot.head_target_yaw, h.yaw_range.max_speed * 0.01), h.yaw_range.min,
                         h.yaw_range.max);
      h.pitch = std::clamp(approach(h.pitch, robot.head_target_pitch, h.pitch_range.max_speed * 0.01),
                           h.pitch_range.min, h.pitch_range.max);
    }
  }
  double yaw() const { return robot.head_state.yaw; }
  double pitch() const { return robot.head_state.pitch; }
};

TEST(Head, PanTurnsRightForABallOnTheRightAndTiltLooksDownForABallBelow) {
  FakeRobot robot;
  Rig rig{robot, {"Head"}};
  rig.engine.activate("Head");
  rig.in("Head", "pan", 1);
  rig.in("Head", "tilt", 1);
  rig.cycle();
  EXPECT_LT(robot.head_target_yaw, 0);
  EXPECT_GT(robot.head_target_pitch, 0);
}

TEST(Head, VelocityPidSettlesOnAStepWithoutOvershootBeyondABound) {
  for (const double target : {40.0, -25.0, 10.0}) {
    HeadLoop loop;
    loop.ball_yaw = [&](double) { return target * kDeg; };
    double max_over = 0, settle = -1;
    for (int i = 0; i < 300; ++i) {  // 3 s
      loop.run(0.01);
      const double err = (loop.yaw() - target * kDeg) / kDeg;
      max_over = std::max(max_over, target > 0 ? err : -err);
      if (std::abs(err) > 0.5)
        settle = -1;
      else if (settle < 0)
        settle = loop.rig.t();
    }
    EXPECT_LT(max_over, 1.5) << "overshoot (deg) towards " << target;
    EXPECT_GE(settle, 0) << target;
    EXPECT_LT(settle, 1.0) << "settling time (s) within 0.5 deg of " << target;
  }
}

TEST(Head, TiltSettlesOnTheBallBelowAndAbove) {
  for (const double target : {20.0, -20.0}) {
    HeadLoop loop;
    loop.ball_pitch = [&](double) { return target * kDeg; };
    double max_over = 0;
    for (int i = 0; i < 200; ++i) {
      loop.run(0.01);
      const double err = (loop.pitch() - target * kDeg) / kDeg;
      max_over = std::max(max_over, target > 0 ? err : -err);
    }
    EXPECT_LT(max_over, 1.5) << target;
    EXPECT_NEAR(loop.pitch() / kDeg, target, 0.5);
  }
}

TEST(Head, IntegralTermTracksAMovingBall) {
  HeadLoop loop;
  loop.ball_yaw = [](double t) { return (-30.0 + 20.0 * t) * kDeg; };  // 20 deg/s across
  loop.run(1.5);
  double worst = 0;
  for (int i = 0; i < 150; ++i) {
    loop.run(0.01);
    worst = std::max(worst, std::abs(loop.yaw() - loop.ball_yaw(loop.rig.t())) / kDeg);
  }
  // A P-only loop lags 20 / 5 = 4 degrees behind a 20 deg/s ball at these gains.
  EXPECT_LT(worst, 2.0);
}

TEST(Head, LimitsAreRespectedAndNothingWindsUpAgainstThem) {
  HeadLoop loop;
  const auto& yr = loop.robot.head_state.yaw_range;
  const auto& pr = loop.robot.head_state.pitch_range;
  loop.ball_yaw = [](double t) { return (t < 3 ? 170.0 : 60.0) * kDeg; };   // beyond 119.5, then back
  loop.ball_pitch = [](double t) { return (t < 3 ? 60.0 : 10.0) * kDeg; };  // beyond 29.5 (down)
  loop.run(3);
  EXPECT_NEAR(loop.yaw(), yr.max, 1e-9);
  EXPECT_NEAR(loop.pitch(), pr.max, 1e-9);
  loop.min_yaw = loop.min_pitch = 1e9;
  loop.run(1);
  // Back on target a second later, with no overshoot from an integral held at the limit.
  EXPECT_NEAR(loop.yaw() / kDeg, 60.0, 0.5);
  EXPECT_NEAR(loop.pitch() / kDeg, 10.0, 0.5);
  EXPECT_LE(loop.max_yaw, yr.max);
  EXPECT_GE(loop.min_yaw, 60 * kDeg - 1.5 * kDeg);
  EXPECT_LE(loop.max_pitch, pr.max);
  EXPECT_GE(loop.min_pitch, 10 * kDeg - 1.5 * kDeg);
}

TEST(Head, ZeroStopsTheAxisAtOnce) {
  HeadLoop loop;
  loop.rig.in("Head", "pan", 0.8);
  loop.rig.cycle();
  loop.robot.head_state.yaw = loop.robot.head_target_yaw;
  loop.rig.in("Head", "pan", 0);
  for (int i = 0; i < 10; ++i) loop.rig.cycle();
  EXPECT_DOUBLE_EQ(loop.robot.head_target_yaw, loop.robot.head_state.yaw);
}

TEST(Head, PositionModeReachesClampedTargetsAndReportsDegrees) {
  FakeRobot robot;
  Rig rig{robot, {"Head"}};
  rig.engine.activate("Head");
  rig.choose("Head", "mode", "position");
  rig.in("Head", "pan_deg", 45);
  rig.in("Head", "tilt_deg", 60);  // beyond the 29.5 degree limit: clamped
  rig.cycle();
  EXPECT_NEAR(robot.head_target_yaw, 45 * kDeg, 1e-9);
  EXPECT_NEAR(robot.head_target_pitch, robot.head_state.pitch_range.max, 1e-9);
  EXPECT_FALSE(rig.out("Head", "at_target"));
  robot.head_state.yaw = robot.head_target_yaw;
  robot.head_state.pitch = robot.head_target_pitch;
  for (int i = 0; i < 4; ++i) rig.cycle();
  EXPECT_TRUE(rig.out("Head", "at_target"));
  EXPECT_NEAR(rig.out("Head", "pan_deg"), 45, 1e-9);
  EXPECT_NEAR(rig.out("Head", "tilt_deg"), robot.head_state.pitch_range.max / kDeg, 1e-9);
}

}  // namespace
}  // namespace activa::test
