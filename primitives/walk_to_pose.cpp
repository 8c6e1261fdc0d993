// WalkToPose: walks to a place on the field and turns to a heading there (a kick-off position in
// READY). Where the robot is comes from the goals: each fresh pose Perception computes from a
// goal's posts corrects an estimate that, in between, moves by the walk this component commands
// (the walk engine's odometry, without the slip the real floor adds). The state that runs it
// sets Perception's stimulus to goals and moves the head so that a goal comes into view;
// Perception is held as a provider so it stays active and is read after this cycle's frame.
//
// Far from the target it turns towards it (or its back to it, whichever is the shorter turn) and
// walks; near, it walks sideways and forwards at once while turning to the final heading, which
// the walk allows (Body, by the paper's design, never combines them). Until the first fix it
// stands (the head scans), and after `search_s` without one it turns on the spot, so that a goal
// comes into view.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/component.hpp"
#include "engine/core/registry.hpp"
#include "platform/angles.hpp"
#include "platform/robot.hpp"

namespace activa::primitives {

struct WalkToPose : Component {
  WalkToPose() : Component(10.0) {}

  NumberIn x = number_in("x", 0, -10, 10, "target, m, field frame (+x towards the goal we attack)");
  NumberIn y = number_in("y", 0, -10, 10, "target, m, field frame (left +)");
  NumberIn heading = number_in("theta_deg", 0, -180, 180, "heading at the target, 0 facing the goal we attack");
  NumberIn tolerance = number_in("tolerance_m", 0.15, 0.02, 2.0, "arrived within this distance");
  NumberIn search_s = number_in("search_s", 4, 0, 60, "without a fix for this long at the start: turn to find a goal");

  BoolOut arrived = bool_out("arrived", "at the target and heading (until pushed 2 tolerances away)");
  BoolOut localised = bool_out("localised", "a goal gave a pose since the start");
  NumberOut est_x = number_out("x", "estimated pose, m");
  NumberOut est_y = number_out("y");
  NumberOut est_theta = number_out("theta_deg");
  NumberOut distance = number_out("distance_m", "to the target, by the estimate");

  Child<> perception = child("Perception", Role::Provider);

  void on_start(const Context& ctx) override {
    activate(perception);
    Component& p = perception.component();
    pose_valid_ = p.output_index("pose_valid");
    pose_x_ = p.output_index("pose_x");
    pose_y_ = p.output_index("pose_y");
    pose_theta_ = p.output_index("pose_theta_deg");
    started_ = ctx.t();
    cmd_ = {};
    fixed_ = false;
    arrived.set(false);
    localised.set(false);
  }

  void step(const Context& ctx) override {
    auto& robot = ctx.get<platform::Robot>();
    const platform::WalkLimits lim = robot.walk_limits();
    // Odometry: what the last command moved us by since the previous step.
    const double dt = ctx.dt();
    pose_.x() += (std::cos(pose_.z()) * cmd_.forward * lim.max_forward - std::sin(pose_.z()) * cmd_.sideways * lim.max_sideways) * dt;
    pose_.y() += (std::sin(pose_.z()) * cmd_.forward * lim.max_forward + std::cos(pose_.z()) * cmd_.sideways * lim.max_sideways) * dt;
    pose_.z() = wrap(pose_.z() + cmd_.turn * lim.max_turn * dt);
    correct();

    cmd_ = command(ctx.t());
    if (cmd_.forward == 0 && cmd_.sideways == 0 && cmd_.turn == 0)
      robot.stop_walk();
    else
      robot.walk(cmd_);
    est_x.set(pose_.x());
    est_y.set(pose_.y());
    est_theta.set(platform::degrees(pose_.z()));
  }

  void on_stop(const Context& ctx) override {
    ctx.get<platform::Robot>().stop_walk();
    cmd_ = {};
  }

 private:
  static double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

  // A fresh pose from a goal pulls the estimate halfway (the first one sets it): one fix with a
  // post a few pixels off does not throw the robot around, and a few fixes converge.
  void correct() {
    const Component& p = perception.component();
    if (p.output(pose_valid_) == 0) return;
    const Eigen::Vector3d fix(p.output(pose_x_), p.output(pose_y_), platform::radians(p.output(pose_theta_)));
    if (fixed_ && fix == last_fix_) return;  // the same frame's pose again (Perception keeps it until the next)
    last_fix_ = fix;
    if (!fixed_) {
      pose_ = fix;
    } else {
      pose_.head<2>() += 0.5 * (fix.head<2>() - pose_.head<2>());
      pose_.z() = wrap(pose_.z() + 0.5 * wrap(fix.z() - pose_.z()));
    }
    fixed_ = true;
    localised.set(true);
  }

  platform::WalkCommand command(double now) {
    if (!fixed_) {
      arrived.set(false);
      return {0, 0, now - started_ >= search_s ? 0.6 : 0.0};
    }
    const Eigen::Vector2d to_field = Eigen::Vector2d(x, y) - pose_.head<2>();
    const double c = std::cos(pose_.z()), s = std::sin(pose_.z());
    const Eigen::Vector2d to(c * to_field.x() + s * to_field.y(), -s * to_field.x() + c * to_field.y());  // robot frame
    const double d = to.norm();
    const double final_error = wrap(platform::radians(heading) - pose_.z());
    distance.set(d);
    if (arrived && (d > 2 * tolerance || std::abs(final_error) > 0.5)) arrived.set(false);
    if (!arrived && d < tolerance && std::abs(final_error) < 0.17) arrived.set(true);
    if (arrived) return {};
    if (d > 0.5) {  // far: face the target, or turn the back to it when that is the shorter turn, and walk
      const double bearing = std::atan2(to.y(), to.x());
      const bool back = std::abs(bearing) > std::numbers::pi / 2;
      const double turn = back ? wrap(bearing - std::numbers::pi) : bearing;
      const double speed = std::abs(turn) < 0.5 ? std::cos(turn) : 0.0;
      return {back ? -speed : speed, 0.0, std::clamp(1.5 * turn, -1.0, 1.0)};
    }
    // Near: straight there, turning to the final heading on the way.
    return {std::clamp(to.x() / 0.3, -1.0, 1.0), std::clamp(to.y() / 0.15, -1.0, 1.0), std::clamp(1.5 * final_error, -1.0, 1.0)};
  }

  int pose_valid_ = -1, pose_x_ = -1, pose_y_ = -1, pose_theta_ = -1;
  Eigen::Vector3d pose_ = Eigen::Vector3d::Zero(), last_fix_ = Eigen::Vector3d::Zero();
  platform::WalkCommand cmd_;
  bool fixed_ = false;
  double started_ = 0;
};

ACTIVA_REGISTER_COMPONENT(WalkToPose);

}  // namespace activa::primitives
