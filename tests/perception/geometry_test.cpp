#include <gtest/gtest.h>

#include <cmath>

#include "primitives/vision/geometry.hpp"

namespace activa::perception {
namespace {

// A camera at height h in the robot frame, looking forward and pitched down by `pitch`.
Eigen::Isometry3d camera_pose(double x, double y, double h, double pitch, double yaw = 0.0) {
  // Camera axes (x right, y down, z forward) in a robot-aligned frame with no rotation.
  Eigen::Matrix3d cam_to_body;
  cam_to_body << 0, 0, 1,  //
      -1, 0, 0,            //
      0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, h);
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix() *
               cam_to_body;
  return t;
}

platform::CameraIntrinsics nao_v3() {
  platform::CameraIntrinsics in;
  in.width = 640;
  in.height = 480;
  in.hfov = 47.8 * M_PI / 180;
  in.vfov = 36.8 * M_PI / 180;
  return in;
}

TEST(Geometry, PinholeRayAndProjectionAreInverse) {
  const auto cam = PinholeCamera::from(nao_v3());
  EXPECT_NEAR(cam.fx, 320 / std::tan(47.8 * M_PI / 360), 1e-9);
  const Eigen::Vector3d r = cam.ray(100, 400);
  const Eigen::Vector2d px = cam.project(3 * r);
  EXPECT_NEAR(px.x(), 100, 1e-9);
  EXPECT_NEAR(px.y(), 400, 1e-9);
  // The pixel at the image centre (between 319 and 320) looks down the optical axis.
  EXPECT_NEAR(cam.ray(319.5, 239.5).x(), 0, 1e-12);
}

TEST(Geometry, HalfHeightLogUsesTheSameFieldOfView) {
  const auto full = PinholeCamera::from(nao_v3());
  const auto half = PinholeCamera::from(nao_v3(), 640, 240);
  EXPECT_NEAR(half.fy * 2, full.fy, 1e-9);
  EXPECT_NEAR(half.ray(10, 99.5).y(), full.ray(10, 199.5).y(), 1e-9);
}

TEST(Geometry, GroundPointOfAKnownBall) {
  const auto cam = PinholeCamera::from(nao_v3());
  for (double pitch : {0.3, 0.5, 0.8}) {
    for (double yaw : {-0.4, 0.0, 0.3}) {
      const auto pose = camera_pose(0.05, 0.01, 0.45, pitch, yaw);
      const Eigen::Vector3d ball(1.2, -0.3, kBallRadius);
      const Eigen::Vector3d in_cam = pose.inverse() * ball;
      if (in_cam.z() <= 0) continue;
      const Eigen::Vector2d px = cam.project(in_cam);
      Detection d;
      d.visible = true;
      d.cx = px.x();
      d.cy = px.y();
      const auto g = ball_on_ground(d, pose, cam);
      ASSERT_TRUE(g) << pitch << " " << yaw;
      EXPECT_NEAR(g->x(), 1.2, 1e-9);
      EXPECT_NEAR(g->y(), -0.3, 1e-9);
    }
  }
}

TEST(Geometry, PixelAboveTheHorizonHasNoGroundPoint) {
  const auto cam = PinholeCamera::from(nao_v3());
  const auto pose = camera_pose(0, 0, 0.45, 0.0);  // looking straight ahead
  EXPECT_FALSE(ground_point(pose, cam, 320, 100));  // above the image centre: sky
  EXPECT_TRUE(ground_point(pose, cam, 320, 400));
  Detection invisible;
  EXPECT_FALSE(ball_on_ground(invisible, pose, cam));
}

// Field: yellow goal at x = +3 (posts at y = +-0.7). Facing it from the field, +y is left.
GoalPosts yellow_goal() { return {{3.0, 0.7}, {3.0, -0.7}}; }

Eigen::Vector2d to_robot(const Pose2d& robot, const Eigen::Vector2d& field_point) {
  const Eigen::Vector2d d = field_point - Eigen::Vector2d(robot.x, robot.y);
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

TEST(Geometry, TwoCircleLocalisationKeepsTheInFieldSolution) {
  const GoalPosts goal = yellow_goal();
  for (const Pose2d truth : {Pose2d{0.0, 0.0, 0.0}, Pose2d{1.5, 1.0, -0.4}, Pose2d{2.2, -1.2, 0.9},
                             Pose2d{-1.0, 0.5, 0.2}}) {
    const auto r = pose_from_posts(to_robot(truth, goal.left), to_robot(truth, goal.right), goal);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->pose.x, truth.x, 1e-9);
    EXPECT_NEAR(r->pose.y, truth.y, 1e-9);
    EXPECT_NEAR(r->pose.theta, truth.theta, 1e-9);
    // The mirror image behind the goal line is the rejected one.
    EXPECT_NEAR(r->mirrored.x, 6.0 - truth.x, 1e-9);
    EXPECT_NEAR(r->mirrored.y, truth.y, 1e-9);
  }
}

TEST(Geometry, TwoCircleLocalisationForTheOtherGoal) {
  const GoalPosts blue{{-3.0, -0.7}, {-3.0, 0.7}};  // facing -x, left is -y
  const Pose2d truth{-1.0, 0.8, 2.8};
  const auto r = pose_from_posts(to_robot(truth, blue.left), to_robot(truth, blue.right), blue);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pose.x, -1.0, 1e-9);
  EXPECT_NEAR(r->pose.y, 0.8, 1e-9);
  EXPECT_NEAR(r->pose.theta, 2.8, 1e-9);
  EXPECT_LT(r->mirrored.x, -3.0);
}

TEST(Geometry, InconsistentDistancesAreRefused) {
  const GoalPosts goal = yellow_goal();
  EXPECT_FALSE(pose_from_posts({0.2, 0.0}, {0.3, 0.0}, goal));  // circles far apart
  EXPECT_FALSE(pose_from_posts({0.0, 0.0}, {1.0, 0.0}, goal));  // zero distance
  // Slightly too short (noise): the tangent point, on the goal line's foot.
  const auto r = pose_from_posts({0.0, 0.69}, {0.0, -0.69}, goal);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pose.x, 3.0, 1e-6);
  EXPECT_NEAR(r->pose.y, 0.0, 1e-6);
}

TEST(Geometry, PoseFromAGoalDetectionThroughTheCamera) {
  const auto cam = PinholeCamera::from(nao_v3());
  const GoalPosts goal = yellow_goal();
  const Pose2d truth{0.8, 0.4, 0.1};
  const auto pose = camera_pose(0.05, 0.0, 0.45, 0.25);
  Detection d;
  d.visible = d.posts_visible = true;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d p = to_robot(truth, k == 0 ? goal.left : goal.right);
    const Eigen::Vector2d px = cam.project(pose.inverse() * Eigen::Vector3d(p.x(), p.y(), 0.0));
    (k == 0 ? d.left_post : d.right_post) = {px.x(), px.y()};
  }
  EXPECT_LT(d.left_post.x, d.right_post.x);
  const auto r = pose_from_goal(d, pose, cam, goal);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->pose.x, 0.8, 1e-6);
  EXPECT_NEAR(r->pose.y, 0.4, 1e-6);
  EXPECT_NEAR(r->pose.theta, 0.1, 1e-6);
  d.posts_visible = false;
  EXPECT_FALSE(pose_from_goal(d, pose, cam, goal));
}

}  // namespace
}  // namespace activa::perception
