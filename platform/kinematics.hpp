// Forward kinematics of the parts the platform needs: the cameras on the head and the feet
// (for kicks). Robot frame: origin on the floor under the torso, x forward, y left, z up.
#pragma once

#include <Eigen/Geometry>

#include "platform/robot_config.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

// How the torso stands: height of its origin above the floor, and its tilt (fallen: |pitch| ~ pi/2).
struct TorsoPose {
  double height = 0.0;
  double roll = 0.0;
  double pitch = 0.0;  // > 0 leans forward
};

// The torso height when standing in the config's standing posture, from the leg chain,
// so that the soles touch the floor.
double standing_torso_height(const RobotConfig& cfg);

// Camera pose (robot_T_camera, camera axes OpenCV-style) from head yaw/pitch and the torso.
Eigen::Isometry3d camera_pose(const RobotConfig& cfg, CameraId id, double head_yaw, double head_pitch,
                              const TorsoPose& torso);

// One leg's joint angles that move the foot (radians, Nao sign conventions:
// hip pitch < 0 swings the leg forward, knee > 0 bends, ankle pitch < 0 lifts the toes,
// hip roll > 0 moves the foot to +y for either leg).
struct LegAngles {
  double hip_roll = 0.0;
  double hip_pitch = 0.0;
  double knee_pitch = 0.0;
  double ankle_pitch = 0.0;
};

// The foot as a segment heel -> toe at the height of the foot's middle, in the robot frame,
// for a robot standing upright at the given torso height.
struct FootSegment {
  Eigen::Vector3d heel = Eigen::Vector3d::Zero();
  Eigen::Vector3d toe = Eigen::Vector3d::Zero();
  Eigen::Vector3d sole_centre = Eigen::Vector3d::Zero();  // under the ankle, on the sole
};
FootSegment foot_segment(const BodyDims& body, bool left, const LegAngles& leg, double torso_height);

// Pinhole camera: fx = (width/2)/tan(hfov/2), fy likewise, principal point at the image centre.
// Image coordinates are continuous: pixel (col, row) covers [col, col+1) x [row, row+1), so its
// centre is (col + 0.5, row + 0.5).
class PinholeCamera {
 public:
  PinholeCamera(const CameraIntrinsics& in, const Eigen::Isometry3d& robot_T_camera);

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  const Eigen::Isometry3d& pose() const { return pose_; }

  // Direction (unit) of the ray through an image point, in the camera / robot frame.
  Eigen::Vector3d ray_camera(const Eigen::Vector2d& px) const;
  Eigen::Vector3d ray_robot(const Eigen::Vector2d& px) const;
  // Image point of a robot-frame point; false when it is behind (or on) the camera plane.
  bool project(const Eigen::Vector3d& p_robot, Eigen::Vector2d& px) const;
  // Where the ray through px meets the plane z = h (robot frame); false when it does not
  // (parallel, or the plane is behind the camera).
  bool pixel_to_plane(const Eigen::Vector2d& px, double h, Eigen::Vector3d& out) const;
  bool pixel_to_ground(const Eigen::Vector2d& px, Eigen::Vector3d& out) const { return pixel_to_plane(px, 0.0, out); }
  bool in_image(const Eigen::Vector2d& px) const;

 private:
  CameraIntrinsics in_;
  Eigen::Isometry3d pose_;
  Eigen::Isometry3d inv_;
  double fx_, fy_, cx_, cy_;
};

}  // namespace activa::platform
