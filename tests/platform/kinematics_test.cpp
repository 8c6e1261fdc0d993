// Camera kinematics and the pinhole model.
#include <gtest/gtest.h>

#include "platform/kinematics.hpp"
#include "sim_fixture.hpp"

namespace activa::platform {
namespace {
using namespace testing;

TEST(Kinematics, StandingTorsoHeightFollowsTheLegChain) {
  const RobotConfig cfg = default_setup().robot;
  const double h = standing_torso_height(cfg);
  EXPECT_GT(h, 0.29);
  EXPECT_LT(h, 0.335);  // straight legs: 0.085 + 0.1 + 0.10274 + 0.04511
}

TEST(Kinematics, CameraLooksForwardAndDownByItsMountPitch) {
  const RobotConfig cfg = default_setup().robot;
  const TorsoPose torso{standing_torso_height(cfg), 0, 0};
  const Eigen::Isometry3d top = camera_pose(cfg, CameraId::Top, 0, 0, torso);
  const Eigen::Isometry3d bottom = camera_pose(cfg, CameraId::Bottom, 0, 0, torso);
  // Optical axis (camera z) in the robot frame.
  const Eigen::Vector3d zt = top.linear().col(2), zb = bottom.linear().col(2);
  EXPECT_NEAR(zt.x(), 1.0, 1e-9);
  EXPECT_NEAR(std::asin(-zb.z()), 40 * kDeg, 1e-9);
  // Camera x is the robot's right, camera y points down.
  EXPECT_NEAR(top.linear().col(0).y(), -1.0, 1e-9);
  EXPECT_NEAR(top.linear().col(1).z(), -1.0, 1e-9);
  EXPECT_NEAR(top.translation().z(), torso.height + 0.1265 + 0.0679, 1e-9);
  EXPECT_NEAR(top.translation().x(), 0.0539, 1e-9);
}

TEST(Kinematics, HeadYawTurnsTheCameraLeft) {
  const RobotConfig cfg = default_setup().robot;
  const TorsoPose torso{standing_torso_height(cfg), 0, 0};
  const Eigen::Isometry3d p = camera_pose(cfg, CameraId::Top, 90 * kDeg, 0, torso);
  EXPECT_NEAR(p.linear().col(2).y(), 1.0, 1e-9);
}

TEST(Kinematics, GroundPointRoundTripWithin1PxAnd1Cm) {
  const RobotConfig cfg = default_setup().robot;
  const TorsoPose torso{standing_torso_height(cfg), 0, 0};
  for (CameraId id : {CameraId::Top, CameraId::Bottom}) {
    for (double pitch : {-0.2, 0.0, 0.3, 0.5}) {
      for (double yaw : {-0.5, 0.0, 0.7}) {
        const PinholeCamera cam(cfg.camera(id).intrinsics, camera_pose(cfg, id, yaw, pitch, torso));
        int checked = 0;
        for (int u = 20; u < 640; u += 100) {
          for (int v = 20; v < 480; v += 90) {
            const Eigen::Vector2d px(u + 0.5, v + 0.5);
            Eigen::Vector3d g;
            if (!cam.pixel_to_ground(px, g)) continue;
            if (g.head<2>().norm() > 8.0) continue;  // near the horizon 1 px is metres
            Eigen::Vector2d back;
            ASSERT_TRUE(cam.project(g, back));
            EXPECT_LT((back - px).norm(), 1.0);
            // And from the field point: project, back-project.
            Eigen::Vector3d g2;
            ASSERT_TRUE(cam.pixel_to_ground(back, g2));
            EXPECT_LT((g2 - g).norm(), 0.01);
            EXPECT_NEAR(g.z(), 0.0, 1e-9);
            ++checked;
          }
        }
        if (pitch > 0.2 || id == CameraId::Bottom) {
          EXPECT_GT(checked, 10);
        }
      }
    }
  }
}

TEST(Kinematics, PrincipalPointIsTheOpticalAxis) {
  const RobotConfig cfg = default_setup().robot;
  const PinholeCamera cam(cfg.top.intrinsics, Eigen::Isometry3d::Identity());
  const Eigen::Vector3d ray = cam.ray_camera(Eigen::Vector2d(320, 240));
  EXPECT_NEAR(ray.z(), 1.0, 1e-12);
  // The image edge is half the field of view off axis.
  const Eigen::Vector3d edge = cam.ray_camera(Eigen::Vector2d(640, 240));
  EXPECT_NEAR(std::atan2(edge.x(), edge.z()), cfg.top.intrinsics.hfov / 2, 1e-12);
  Eigen::Vector2d px;
  EXPECT_FALSE(cam.project(Eigen::Vector3d(0, 0, -1), px));  // behind
}

TEST(Kinematics, PixelToRaisedPlane) {
  const RobotConfig cfg = default_setup().robot;
  const TorsoPose torso{standing_torso_height(cfg), 0, 0};
  const PinholeCamera cam(cfg.bottom.intrinsics, camera_pose(cfg, CameraId::Bottom, 0, 0, torso));
  const Eigen::Vector3d ball_centre(0.5, 0.1, 0.0325);
  Eigen::Vector2d px;
  ASSERT_TRUE(cam.project(ball_centre, px));
  Eigen::Vector3d p;
  ASSERT_TRUE(cam.pixel_to_plane(px, 0.0325, p));
  EXPECT_LT((p - ball_centre).norm(), 1e-9);
}

TEST(Kinematics, FootSegmentStandsOnTheFloor) {
  const RobotConfig cfg = default_setup().robot;
  const double h = standing_torso_height(cfg);
  LegAngles a{0, -25 * kDeg, 50 * kDeg, -25 * kDeg};
  const FootSegment f = foot_segment(cfg.body, true, a, h);
  EXPECT_NEAR(f.sole_centre.z(), 0.0, 1e-9);
  EXPECT_NEAR(f.sole_centre.y(), 0.05, 1e-9);
  EXPECT_GT(f.toe.x(), f.heel.x());
}

}  // namespace
}  // namespace activa::platform
