// A robot whose sensors a test sets and whose commands a test reads: for unit-testing
// primitives without the simulator.
#pragma once

#include <map>
#include <stdexcept>
#include <string>

#include "platform/robot.hpp"

namespace activa::test {

class FakeRobot : public platform::Robot {
 public:
  double now = 0.0;
  platform::CameraId camera = platform::CameraId::Bottom;
  bool has_frame = false;
  platform::Frame frame;
  platform::CameraIntrinsics intr{640, 480, 0.8343, 0.6423};  // 47.8 x 36.8 degrees
  platform::HeadState head_state{0, 0, {-2.0857, 2.0857, 4.0}, {-0.6720, 0.5149, 4.0}};
  double head_target_yaw = 0, head_target_pitch = 0;
  platform::WalkCommand walk_cmd;
  bool is_walking = false;
  int walk_calls = 0, stop_calls = 0;
  platform::WalkLimits limits{0.1, 0.05, 0.5};
  std::vector<platform::JointSequence> played;
  platform::MovementStatus status;
  std::map<std::string, platform::JointRange> joints;
  std::map<std::string, double> angles;
  Eigen::Vector2d torso{0, 0};
  platform::Sonar sonars;
  platform::Bumpers bump;
  Eigen::Isometry3d top_pose = Eigen::Isometry3d::Identity(), bottom_pose = Eigen::Isometry3d::Identity();

  double time() const override { return now; }
  void select_camera(platform::CameraId id) override { camera = id; }
  platform::CameraId selected_camera() const override { return camera; }
  const platform::Frame* latest_frame() const override { return has_frame ? &frame : nullptr; }
  platform::CameraIntrinsics intrinsics(platform::CameraId) const override { return intr; }
  void set_head_target(double yaw, double pitch) override {
    head_target_yaw = yaw;
    head_target_pitch = pitch;
  }
  platform::HeadState head() const override { return head_state; }
  void walk(const platform::WalkCommand& cmd) override {
    walk_cmd = cmd;
    is_walking = true;
    ++walk_calls;
  }
  void stop_walk() override {
    walk_cmd = {};
    is_walking = false;
    ++stop_calls;
  }
  bool walking() const override { return is_walking; }
  platform::WalkLimits walk_limits() const override { return limits; }
  void play(const platform::JointSequence& seq) override {
    played.push_back(seq);
    status.playing = true;
    status.done = false;
    status.progress = 0;
    status.id++;
  }
  platform::MovementStatus movement() const override { return status; }
  platform::JointRange joint_range(const std::string& j) const override { return joints.at(j); }
  bool has_joint(const std::string& j) const override { return joints.count(j) > 0; }
  double joint_angle(const std::string& j) const override {
    auto it = angles.find(j);
    return it == angles.end() ? 0.0 : it->second;
  }
  Eigen::Vector2d torso_angles() const override { return torso; }
  platform::Sonar sonar() const override { return sonars; }
  platform::Bumpers bumpers() const override { return bump; }
  Eigen::Isometry3d camera_pose(platform::CameraId id) const override {
    return id == platform::CameraId::Top ? top_pose : bottom_pose;
  }
};

}  // namespace activa::test
