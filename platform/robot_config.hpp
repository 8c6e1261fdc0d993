// The robot's body, cameras, joints, walk, fall, kick and sonar, loaded from YAML
// (platform/config/nao_v32.yaml). Angles are radians here, whatever unit the file uses.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>

#include "engine/files/result.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

using JointTable = std::map<std::string, JointRange>;
using Posture = std::map<std::string, double>;  // joint -> radians

// Camera images larger than this are refused at load (the renderer and OpenCV would try).
inline constexpr int kMaxCameraSide = 4096;

struct CameraMount {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the head-pitch frame
  double pitch = 0.0;                                  // radians, down positive
  CameraIntrinsics intrinsics;
};

struct BodyDims {
  double neck_offset_z = 0.0;
  double hip_offset_y = 0.0;
  double hip_offset_z = 0.0;
  double thigh_length = 0.0;
  double tibia_length = 0.0;
  double foot_height = 0.0;
  double toe_length = 0.0;
  double heel_length = 0.0;
  double foot_radius = 0.0;
  double collision_radius = 0.0;
  double height = 0.0;
  double width = 0.0;
  double depth = 0.0;
  double fallen_torso_height = 0.0;
};

struct WalkParams {
  WalkLimits limits;
  double max_accel_forward = 0.0;
  double max_accel_sideways = 0.0;
  double max_accel_turn = 0.0;
  double noise_relative = 0.0;
  double noise_turn_drift = 0.0;
  double noise_period = 0.5;
};

struct FallParams {
  double duration = 0.6;
  double collision_speed = 0.3;
  double front_push_max = 0.0;  // radians
  double back_push_min = 0.0;
  double posture_tolerance = 0.0;
};

struct KickParams {
  double gain = 1.0;
  double max_ball_speed = 4.0;
  double min_foot_speed = 0.1;
};

struct SonarParams {
  double max_range = 2.55;
  double min_range = 0.25;
  double angle = 0.35;
  double cone = 0.5;
};

struct RobotConfig {
  std::string name;
  BodyDims body;
  CameraMount top, bottom;
  double fps = 30.0;
  double switch_latency = 0.07;
  JointTable joints;
  Posture standing;
  Posture lying;
  WalkParams walk;
  FallParams fall;
  KickParams kick;
  SonarParams sonar;

  const CameraMount& camera(CameraId id) const { return id == CameraId::Top ? top : bottom; }
};

Result<RobotConfig> parse_robot_config(const std::string& text, const std::string& file);
Result<RobotConfig> load_robot_config(const std::string& path);

}  // namespace activa::platform
