// The robot interface: everything a primitive may touch on a robot, and nothing else.
// Every backend (the embedded simulator, a log replay, a real robot SDK) implements it.
// Units: metres, radians, seconds. Robot frame: origin on the floor under the torso,
// x forward, y left, z up. Camera frame (OpenCV): x right, y down, z along the optical axis.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platform/camera_settings.hpp"

namespace activa::platform {

enum class CameraId : std::uint8_t { Top = 0, Bottom = 1 };

// One YUV422 image as the camera delivers it: per pixel pair (Y0, U, Y1, V).
struct Frame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> yuyv;  // width * height * 2 bytes
  double stamp = 0.0;              // seconds, platform time when the image was exposed
  CameraId camera = CameraId::Bottom;
  std::uint64_t seq = 0;           // increases by one per delivered frame; lets readers spot new ones
};

// Pinhole model of one camera. fx = (width/2) / tan(hfov/2), principal point at the centre.
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double hfov = 0.0;  // radians
  double vfov = 0.0;  // radians
};

struct JointRange {
  double min = 0.0;  // radians
  double max = 0.0;
  double max_speed = 0.0;  // rad/s
};

struct HeadState {
  double yaw = 0.0;    // current angles, radians (yaw > 0 looks left)
  double pitch = 0.0;  // pitch > 0 looks down
  JointRange yaw_range;
  JointRange pitch_range;
};

// Walk command as fractions of the walk engine's maximum speeds, each in [-1, 1].
struct WalkCommand {
  double forward = 0.0;   // +x
  double sideways = 0.0;  // +y (left)
  double turn = 0.0;      // +z (counter-clockwise)
};

struct WalkLimits {
  double max_forward = 0.0;   // m/s
  double max_sideways = 0.0;  // m/s
  double max_turn = 0.0;      // rad/s
};

// A fixed movement as the paper's movement file describes it: per joint, a list of
// target angles and the times (seconds from the start) at which each is reached.
struct JointSequence {
  std::string name;
  std::vector<std::string> joints;
  std::vector<std::vector<double>> angles;  // [joint][keyframe], radians
  std::vector<std::vector<double>> times;   // [joint][keyframe], seconds, increasing
  double duration() const;
};

struct MovementStatus {
  bool playing = false;
  double progress = 0.0;  // [0, 1] of the sequence currently or last played
  bool done = false;      // the last requested sequence finished
  std::uint64_t id = 0;   // increases with every play(); done/progress refer to this one
};

struct Sonar {
  double left = 2.55;   // metres to the nearest echo; the maximum range when nothing is there
  double right = 2.55;
};

struct Bumpers {
  bool left = false;
  bool right = false;
};

class Robot {
 public:
  virtual ~Robot() = default;

  virtual double time() const = 0;  // platform clock, seconds

  // Cameras: one active at a time; switching takes a while during which no frame comes.
  virtual void select_camera(CameraId id) = 0;
  virtual CameraId selected_camera() const = 0;
  virtual const Frame* latest_frame() const = 0;  // nullptr until a frame from the selected camera arrived
  virtual CameraIntrinsics intrinsics(CameraId id) const = 0;

  // Camera settings (paper Fig. 27), per camera, in the Nao's units and ranges
  // (platform/camera_settings.hpp). set_camera_settings answers "" when they are taken, else why
  // not: a value out of range, or "not supported: ..." from a backend whose images cannot change
  // (a log replay); then the settings in use stay. camera_settings() is what is in use, nullopt
  // where there is nothing to set (camera_settings_support() says why; "" where there is).
  virtual std::string set_camera_settings(CameraId id, const CameraSettings& s) {
    (void)id;
    (void)s;
    return camera_settings_support();
  }
  virtual std::optional<CameraSettings> camera_settings(CameraId id) const {
    (void)id;
    return std::nullopt;
  }
  virtual std::string camera_settings_support() const { return "not supported: this backend has no camera settings"; }

  // Head: position targets, moved at the joints' maximum speed, clamped to the limits.
  virtual void set_head_target(double yaw, double pitch) = 0;
  virtual HeadState head() const = 0;

  // Walk: the platform's walk engine.
  virtual void walk(const WalkCommand& cmd) = 0;
  virtual void stop_walk() = 0;
  virtual bool walking() const = 0;
  virtual WalkLimits walk_limits() const = 0;

  // Fixed movements. Playing one stops the walk. Unknown joints were rejected by the parser.
  virtual void play(const JointSequence& seq) = 0;
  virtual MovementStatus movement() const = 0;
  virtual JointRange joint_range(const std::string& joint) const = 0;  // throws std::out_of_range if unknown
  virtual bool has_joint(const std::string& joint) const = 0;

  // Stiffness per joint in [0, 1] (paper 6.3: a joint turned off is moved by hand to where it
  // should be, and its position read back with joint_angle()). 1: the motor follows its targets
  // at full speed; 0: it holds nothing and the joint stays where it is put. A backend that cannot
  // change it (a log replay) keeps every joint at 1 and answers false; an unknown joint, false.
  virtual bool set_stiffness(const std::string& joint, double stiffness) {
    (void)joint;
    (void)stiffness;
    return false;
  }
  virtual double stiffness(const std::string& joint) const {
    (void)joint;
    return 1.0;
  }

  // Sensors.
  virtual double joint_angle(const std::string& joint) const = 0;  // radians: where the joint is
  virtual Eigen::Vector2d torso_angles() const = 0;  // roll, pitch (radians); |pitch| ~ pi/2 when fallen
  virtual Sonar sonar() const = 0;
  virtual Bumpers bumpers() const = 0;

  // Kinematics: the camera's pose in the robot frame from the current joint angles.
  virtual Eigen::Isometry3d camera_pose(CameraId id) const = 0;
};

}  // namespace activa::platform
