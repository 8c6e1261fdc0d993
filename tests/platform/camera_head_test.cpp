// Cameras (frame rate, switching latency) and the head joints (speed, limits).
#include <gtest/gtest.h>

#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

TEST(Camera, FramesComeAt30FpsWithIncreasingSeq) {
  auto sim = make_sim();
  std::uint64_t last = 0;
  int frames = 0;
  for (int i = 0; i < 1000; ++i) {  // 1 s at 1 ms steps
    sim->step(0.001);
    const Frame* f = sim->robot().latest_frame();
    if (f && f->seq != last) {
      EXPECT_EQ(f->seq, last + 1);
      last = f->seq;
      ++frames;
    }
  }
  EXPECT_NEAR(frames, 30, 1);
}

TEST(Camera, SwitchingGivesNoFrameForAbout70ms) {
  auto sim = make_sim();
  run(*sim, 0.5, 0.001);
  ASSERT_NE(sim->robot().latest_frame(), nullptr);
  EXPECT_EQ(sim->robot().latest_frame()->camera, CameraId::Bottom);
  const double t0 = sim->time();
  sim->robot().select_camera(CameraId::Top);
  EXPECT_EQ(sim->robot().selected_camera(), CameraId::Top);
  EXPECT_EQ(sim->robot().latest_frame(), nullptr);
  double first = -1;
  for (int i = 0; i < 300 && first < 0; ++i) {
    sim->step(0.001);
    const Frame* f = sim->robot().latest_frame();
    if (f) {
      EXPECT_EQ(f->camera, CameraId::Top);
      first = sim->time();
    }
  }
  ASSERT_GT(first, 0);
  EXPECT_NEAR(first - t0, 0.070, 0.0021);
  // Selecting the camera already selected costs nothing.
  const std::uint64_t seq = sim->robot().latest_frame()->seq;
  sim->robot().select_camera(CameraId::Top);
  EXPECT_NE(sim->robot().latest_frame(), nullptr);
  run(*sim, 0.04, 0.001);
  EXPECT_GT(sim->robot().latest_frame()->seq, seq);
}

TEST(Head, MovesAtMaxSpeedTowardsTarget) {
  auto sim = make_sim();
  auto& r = sim->robot();
  const double speed = r.head().yaw_range.max_speed;
  r.set_head_target(1.0, 0.0);
  run(*sim, 0.05, 0.001);
  EXPECT_NEAR(r.head().yaw, speed * 0.05, 1e-9);
  run(*sim, 1.0, 0.001);
  EXPECT_NEAR(r.head().yaw, 1.0, 1e-12);
}

TEST(Head, TargetsAreClampedToTheLimits) {
  auto sim = make_sim();
  auto& r = sim->robot();
  r.set_head_target(3.0, -2.0);
  run(*sim, 2.0);
  EXPECT_NEAR(r.head().yaw, 119.5 * kDeg, 1e-9);
  EXPECT_NEAR(r.head().pitch, -38.5 * kDeg, 1e-9);
  r.set_head_target(-3.0, 2.0);
  run(*sim, 2.0);
  EXPECT_NEAR(r.head().yaw, -119.5 * kDeg, 1e-9);
  EXPECT_NEAR(r.head().pitch, 29.5 * kDeg, 1e-9);
  EXPECT_NEAR(r.joint_angle("HeadPitch"), 29.5 * kDeg, 1e-9);
}

TEST(Head, CameraPoseFollowsTheHead) {
  auto sim = make_sim();
  auto& r = sim->robot();
  r.set_head_angles(0.5, 0.2);
  const Eigen::Vector3d axis = r.camera_pose(CameraId::Top).linear().col(2);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), 0.5, 1e-9);
  EXPECT_NEAR(std::asin(-axis.z()), 0.2, 1e-9);
}

}  // namespace
}  // namespace activa::platform
