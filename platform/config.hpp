// Robot, field and simulator parameters, loaded from YAML (platform/config/*.yaml).
// Angles are radians here, whatever unit the file uses.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "engine/files/result.hpp"
#include "platform/robot.hpp"
#include "platform/yuv.hpp"

namespace activa::platform {

using JointTable = std::map<std::string, JointRange>;
using Posture = std::map<std::string, double>;  // joint -> radians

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

enum class GoalColour : std::uint8_t { Yellow, SkyBlue };

struct FieldConfig {
  std::string name;
  double length = 6.0;
  double width = 4.0;
  double line_width = 0.05;
  double border = 0.7;
  double centre_circle_radius = 0.6;
  bool penalty_area = true;
  double penalty_depth = 0.6;
  double penalty_width = 2.2;
  double goal_width = 1.4;
  double goal_height = 0.8;
  double goal_depth = 0.4;
  double post_diameter = 0.1;
  GoalColour plus_x_goal = GoalColour::SkyBlue;
  GoalColour minus_x_goal = GoalColour::Yellow;
  double ball_diameter = 0.065;
  double ball_deceleration = 0.5;
  double ball_damping = 0.3;
  double ball_stop_speed = 0.005;
  double restitution_post = 0.6;
  double restitution_robot = 0.35;
  double restitution_goal_net = 0.1;

  double half_length() const { return length / 2; }
  double half_width() const { return width / 2; }
  double ball_radius() const { return ball_diameter / 2; }
};

struct Colours {
  Rgb ball{}, carpet{}, line{}, yellow{}, sky_blue{}, wall{}, robot_body{}, robot_shade{}, team_red{}, team_blue{};
};

struct SimParams {
  double physics_dt = 0.005;
  double pose_sample_period = 0.5;
  double noise_sigma = 0.0;
  double gain = 1.0;
  Colours colours;
};

// The three configs a simulation needs.
struct SimSetup {
  RobotConfig robot;
  FieldConfig field;
  SimParams sim;
};

Loaded<RobotConfig> load_robot_config(const std::string& path);
Loaded<FieldConfig> load_field_config(const std::string& path);
Loaded<SimParams> load_sim_params(const std::string& path);
Loaded<SimSetup> load_sim_setup(const std::string& robot_path, const std::string& field_path,
                                const std::string& sim_path);

// The defaults shipped in platform/config/ (absolute paths, found from any working directory).
std::string platform_dir();
std::string motions_dir();
std::string default_robot_config_path();  // nao_v32.yaml
std::string default_field_config_path();  // field_spl2009.yaml
std::string default_sim_params_path();    // sim_default.yaml
Loaded<SimSetup> load_default_sim_setup();

}  // namespace activa::platform
