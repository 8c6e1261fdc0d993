// A log-replay backend: the camera delivers frames read from files, so the same Perception
// component that runs on the robot (and in the simulator) runs on logged images, through an
// Engine, with no copy of its code.
//
// Frames are raw YUYV files of a given size (e.g. 640x240 for the nao-2009 log) or PNG/JPEG
// images (converted to YUYV, BT.601 full range, chroma averaged over each pixel pair). One frame
// is delivered per advance(), and the platform clock moves 1/fps per frame, so a host keeps its
// engine clock in step with time(). Nothing moves: head, walk and movement commands are accepted
// and recorded for tests, sensors are neutral (upright, no echo, bumpers free).
//
// camera_pose() comes from a fixed head pose through the robot's kinematics. The default is a
// Nao standing in its walk stance (torso height from the leg chain, ~0.315 m) with the head
// straight ahead (yaw 0, pitch 0): the top camera then looks at the horizon, the bottom one
// 40 degrees down. Logs rarely record the head angles per frame, so ground positions from a
// replay are only as right as this assumed pose.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platform/robot_config.hpp"
#include "platform/robot.hpp"

namespace activa::platform {

struct ReplayOptions {
  std::vector<std::string> files;     // delivered in this order
  int width = 0, height = 0;          // size of raw YUYV files; PNG/JPEG carry their own
  CameraId camera = CameraId::Top;    // the camera that took the frames
  double fps = 30.0;                  // platform time per frame: 1/fps
  double head_yaw = 0.0;              // the fixed head pose behind camera_pose(), radians
  double head_pitch = 0.0;
  std::string robot_config;           // empty: platform/config/nao_v32.yaml
  bool loop = false;                  // start again after the last file (never done(); benches)
  bool cache = false;                 // keep decoded frames, so a loop reads each file once
};

class ReplayRobot : public Robot {
 public:
  // Throws std::runtime_error ("file: message") if the robot config cannot be loaded.
  explicit ReplayRobot(ReplayOptions options);

  // Delivers the next file's frame and moves the clock by 1/fps. False at the end (done()) or
  // when the file is bad: then error() says "file: error: message", no frame is available until the
  // next good one, and the next advance() goes on with the following file.
  bool advance();
  bool done() const { return opts_.files.empty() || (!opts_.loop && next_ >= opts_.files.size()); }
  const std::string& error() const { return error_; }
  // The file of the frame last attempted (empty before the first advance()).
  const std::string& current_file() const { return current_; }
  std::size_t frames_delivered() const { return delivered_; }

  // What the robot was told, for tests.
  double head_target_yaw() const { return target_yaw_; }
  double head_target_pitch() const { return target_pitch_; }
  const WalkCommand& last_walk() const { return walk_; }
  const std::vector<std::string>& played() const { return played_; }
  int camera_switches() const { return switches_; }

  double time() const override { return t_; }
  void select_camera(CameraId id) override;
  CameraId selected_camera() const override { return selected_; }
  const Frame* latest_frame() const override;
  CameraIntrinsics intrinsics(CameraId id) const override { return cfg_.camera(id).intrinsics; }
  void set_head_target(double yaw, double pitch) override;
  HeadState head() const override;
  void walk(const WalkCommand& cmd) override;
  void stop_walk() override;
  bool walking() const override { return walking_; }
  WalkLimits walk_limits() const override { return cfg_.walk.limits; }
  void play(const JointSequence& seq) override;
  MovementStatus movement() const override { return movement_; }
  JointRange joint_range(const std::string& joint) const override { return cfg_.joints.at(joint); }
  bool has_joint(const std::string& joint) const override { return cfg_.joints.count(joint) > 0; }
  double joint_angle(const std::string& joint) const override;
  Eigen::Vector2d torso_angles() const override { return {0.0, 0.0}; }
  Sonar sonar() const override { return {}; }
  Bumpers bumpers() const override { return {}; }
  Eigen::Isometry3d camera_pose(CameraId id) const override;
  // The frames were taken already: no setting can change them.
  std::string camera_settings_support() const override { return "not supported: replay frames are fixed"; }

 private:
  ReplayOptions opts_;
  RobotConfig cfg_;
  double torso_height_ = 0.0;
  double t_ = 0.0;
  std::size_t next_ = 0, delivered_ = 0;
  std::uint64_t seq_ = 0;
  const Frame* current_frame_ = nullptr;  // into frame_ or cache_; nullptr after a bad file
  Frame frame_;
  std::vector<std::optional<Frame>> cache_;
  std::string error_, current_;
  CameraId selected_;
  int switches_ = 0;
  double target_yaw_ = 0.0, target_pitch_ = 0.0;
  WalkCommand walk_;
  bool walking_ = false;
  MovementStatus movement_;
  std::vector<std::string> played_;
};

}  // namespace activa::platform
