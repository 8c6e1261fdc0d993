// The simulated robot behind the Robot interface: a kinematic body on the World's floor, with
// head and leg joints, a walk engine with limits and noise, fixed movements, kicks by foot
// contact, falls and get-ups, and two cameras rendered by the Renderer.
// Time only moves through step(); nothing here reads a wall clock.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "platform/sim/sim_params.hpp"
#include "platform/kinematics.hpp"
#include "platform/robot.hpp"
#include "platform/sim/camera_effect.hpp"
#include "platform/sim/renderer.hpp"
#include "platform/sim/rng.hpp"
#include "platform/sim/world.hpp"

namespace activa::platform::sim {

enum class Stance : std::uint8_t { Upright, Falling, Lying, GettingUp };
enum class FallSide : std::uint8_t { None, Front, Back };

class SimRobot : public Robot {
 public:
  // body: this robot's index in world.bodies().
  SimRobot(const RobotConfig& cfg, const SimParams& sim, World& world, std::size_t body, std::uint64_t seed);

  // --- Robot ---
  double time() const override { return world_.time(); }
  void select_camera(CameraId id) override;
  CameraId selected_camera() const override { return camera_; }
  const Frame* latest_frame() const override { return frame_valid_ ? &frame_ : nullptr; }
  CameraIntrinsics intrinsics(CameraId id) const override { return cfg_.camera(id).intrinsics; }
  void set_head_target(double yaw, double pitch) override;
  HeadState head() const override;
  void walk(const WalkCommand& cmd) override;
  void stop_walk() override { cmd_ = WalkCommand{}; }
  bool walking() const override;
  WalkLimits walk_limits() const override { return cfg_.walk.limits; }
  void play(const JointSequence& seq) override;
  MovementStatus movement() const override { return status_; }
  JointRange joint_range(const std::string& joint) const override { return cfg_.joints.at(joint); }
  bool has_joint(const std::string& joint) const override { return index_.count(joint) > 0; }
  double joint_angle(const std::string& joint) const override { return angles_.at(index_.at(joint)); }
  bool set_stiffness(const std::string& joint, double stiffness) override;
  double stiffness(const std::string& joint) const override;
  Eigen::Vector2d torso_angles() const override { return Eigen::Vector2d(torso_.roll, torso_.pitch); }
  Sonar sonar() const override;
  Bumpers bumpers() const override;
  Eigen::Isometry3d camera_pose(CameraId id) const override;
  // The renderer applies them to the frames it makes from the next one on (camera_effect.hpp).
  std::string set_camera_settings(CameraId id, const CameraSettings& s) override;
  std::optional<CameraSettings> camera_settings(CameraId id) const override { return effect(id).settings(); }
  std::string camera_settings_support() const override { return {}; }

  // --- Simulation (driven by the Simulator) ---
  // One physics sub-step of h seconds ending at world.time() + h; the world is stepped after.
  void step(double h);
  // Renders and delivers a frame if one is due at the current world time.
  void update_camera();
  // A push from the front makes the robot fall on its back, and vice versa; direction is
  // where it falls to.
  void push(FallSide falls_on);

  // --- Ground truth and set-up, for tests, scenarios and logs only ---
  const Body& body() const { return world_.bodies()[body_]; }
  std::size_t body_index() const { return body_; }
  // Among several robots: its name tags the world events it causes ({"robot": name}); none alone.
  void set_name(std::string name) { name_ = std::move(name); }
  const std::string& name() const { return name_; }
  void set_pose(const Eigen::Vector3d& pose);
  void set_head_angles(double yaw, double pitch);  // immediately, clamped
  // A hand moving a joint whose stiffness is 0 (the simulator's stand-in for a person posing the
  // robot): it goes there at once, clamped to its range. A stiff joint resists: false.
  bool move_by_hand(const std::string& joint, double angle);
  Stance stance() const { return stance_; }
  const RobotConfig& config() const { return cfg_; }
  Renderer& renderer() { return renderer_; }
  const CameraEffect& effect(CameraId id) const { return effects_[static_cast<int>(id)]; }
  Eigen::Isometry3d world_T_camera(CameraId id) const;
  Eigen::Vector3d body_velocity() const { return vel_; }  // robot frame: forward, left, turn
  FootSegment foot(bool left) const;                       // robot frame

 private:
  void step_fall(double t_end);
  void step_movement(double t_end, double h);
  void step_head(double h);
  void step_walk(double h);
  void step_kicks(double h);
  void move_joint(std::size_t j, double target, double h);
  LegAngles leg(bool left) const;
  std::size_t idx(const char* joint) const { return index_.at(joint); }
  void emit(const char* type, nlohmann::json fields);

  RobotConfig cfg_;
  World& world_;
  std::size_t body_;
  std::string name_;
  Rng rng_;
  Renderer renderer_;
  std::array<CameraEffect, 2> effects_;  // per CameraId

  // Joints
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::vector<double> angles_;
  std::vector<double> stiffness_;  // per joint, [0, 1]: scales how fast the motor follows
  double head_target_yaw_ = 0.0, head_target_pitch_ = 0.0;

  // Walk
  WalkCommand cmd_;
  Eigen::Vector3d vel_ = Eigen::Vector3d::Zero();  // robot frame: forward, left, turn
  Eigen::Vector4d noise_ = Eigen::Vector4d(1, 1, 1, 0);
  double next_noise_ = 0.0;

  // Fixed movement
  JointSequence seq_;
  std::vector<std::size_t> seq_joints_;
  std::vector<double> seq_start_;
  double seq_t0_ = 0.0;
  MovementStatus status_;
  bool seq_moves_head_ = false;

  // Falls
  Stance stance_ = Stance::Upright;
  FallSide side_ = FallSide::None;
  double fall_t0_ = 0.0;
  double fall_from_pitch_ = 0.0;
  TorsoPose torso_;
  double standing_height_ = 0.0;

  // Kicks: the feet in the world at the previous step, and whether each touched the ball.
  std::array<FootSegment, 2> prev_feet_;
  std::array<bool, 2> touching_{false, false};
  bool feet_valid_ = false;

  // Camera
  CameraId camera_ = CameraId::Bottom;
  double next_frame_ = 0.0;
  bool frame_valid_ = false;
  Frame frame_;
  std::uint64_t seq_counter_ = 0;
};

}  // namespace activa::platform::sim
