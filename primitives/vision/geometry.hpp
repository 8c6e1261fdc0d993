// Perception geometry (paper 5.1.2 and 5.1.3): a pixel back-projected through the pinhole
// camera onto a horizontal plane gives an object's ground position in the robot frame; the
// ground positions of both goal posts, against their known field positions, give the robot's
// pose (two circles intersected on the ground: the paper's torus method with the camera height
// known).
//
// Frames as in platform/robot.hpp: robot frame on the floor, x forward, y left, z up; camera
// frame x right, y down, z along the optical axis. Pixel (u, v) in index coordinates (pixel i
// spans [i, i+1)), principal point at the image centre.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "platform/robot.hpp"
#include "primitives/vision/detection.hpp"

namespace activa::perception {

inline constexpr double kBallRadius = 0.0325;  // m, SPL 2009 ball (65 mm)

struct PinholeCamera {
  double fx = 1, fy = 1, cx = 0, cy = 0;  // pixels
  int width = 0, height = 0;

  // The intrinsics' fields of view spread over the image actually delivered: a 640x240 log of
  // every second row of a 640x480 camera has the same vfov over half the rows.
  static PinholeCamera from(const platform::CameraIntrinsics& in, int image_width, int image_height);
  static PinholeCamera from(const platform::CameraIntrinsics& in) { return from(in, in.width, in.height); }

  Eigen::Vector3d ray(double u, double v) const {  // camera frame, z = 1
    return {(u + 0.5 - cx) / fx, (v + 0.5 - cy) / fy, 1.0};
  }
  // Inverse of ray(): the pixel index coordinates of a camera-frame point (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx - 0.5, fy * p.y() / p.z() + cy - 0.5};
  }
};

// Where the ray through pixel (u, v) meets the plane z = plane_z of the robot frame;
// nullopt when the ray does not go down to it (pixel at or above the plane's horizon).
std::optional<Eigen::Vector2d> ground_point(const Eigen::Isometry3d& camera_to_robot, const PinholeCamera& cam, double u,
                                            double v, double plane_z = 0.0);

// The ball's centre on the ground (robot frame, x/y in metres): the ball's pixel centre
// intersected with the plane at the ball's radius.
std::optional<Eigen::Vector2d> ball_on_ground(const Detection& ball, const Eigen::Isometry3d& camera_to_robot,
                                              const PinholeCamera& cam, double ball_radius = kBallRadius);

// Field geometry of one goal, in the field frame: the bottom points of its posts, named as a
// player inside the field facing that goal sees them (left post on the left).
struct GoalPosts {
  Eigen::Vector2d left;
  Eigen::Vector2d right;
};

struct Pose2d {
  double x = 0, y = 0, theta = 0;  // field frame; theta = robot x axis from field x, radians
};

struct PoseFromGoal {
  Pose2d pose;      // the in-field solution
  Pose2d mirrored;  // the rejected one, behind the goal line
  double distance_left = 0, distance_right = 0;  // robot origin to each post on the ground, m
};

// Two-circle localisation from the posts' ground positions in the robot frame.
std::optional<PoseFromGoal> pose_from_posts(const Eigen::Vector2d& left_in_robot, const Eigen::Vector2d& right_in_robot,
                                            const GoalPosts& field);

// Same from a goal detection with both posts visible (projects the post bottoms first).
std::optional<PoseFromGoal> pose_from_goal(const Detection& goal, const Eigen::Isometry3d& camera_to_robot,
                                           const PinholeCamera& cam, const GoalPosts& field);

}  // namespace activa::perception
