// What the robot knows of itself and the ball, as the GameController's return message and the
// team message carry it: fallen (Inertial), the last ball Perception saw and when, and the last
// goal-based pose. Read from those components' outputs without holding them (whoever activates
// them decides what they look at), so it is the last thing they saw.
#pragma once

#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "engine/core/component.hpp"
#include "engine/core/engine.hpp"
#include "platform/angles.hpp"

namespace activa::primitives {

// Outputs of a component one reads but does not hold; missing ones read as 0.
class OutputReader {
 public:
  OutputReader() = default;
  OutputReader(const Component* c, std::initializer_list<const char*> names) : c_(c) {
    for (const char* n : names) index_.push_back(c ? c->output_index(n) : -1);
  }
  double operator[](std::size_t i) const { return c_ && index_[i] >= 0 ? c_->output(index_[i]) : 0.0; }
  bool active() const { return c_ && c_->active(); }  // an inactive one shows what it saw last

 private:
  const Component* c_ = nullptr;
  std::vector<int> index_;
};

class RobotStatus {
 public:
  void attach(const Engine& e) {
    inertial_ = OutputReader(e.find("Inertial"), {"fallen"});
    perception_ = OutputReader(e.find("Perception"), {"ball_visible", "ball_ground_valid", "ball_ground_x",
                                                      "ball_ground_y", "pose_valid", "pose_x", "pose_y",
                                                      "pose_theta_deg"});
  }

  // Once per step of the reader.
  void update(double now) {
    fallen_ = inertial_.active() && inertial_[0] != 0;
    if (!perception_.active()) return;
    if (perception_[0] != 0) {
      ball_seen_at_ = now;
      if (perception_[1] != 0) ball_m_ = {perception_[2], perception_[3]};
    }
    if (perception_[4] != 0) {
      pose_valid_ = true;
      pose_ = {perception_[5], perception_[6], platform::radians(perception_[7])};
    }
  }

  bool fallen() const { return fallen_; }
  bool ball_seen() const { return ball_seen_at_ >= 0; }
  double ball_age(double now) const { return ball_seen() ? now - ball_seen_at_ : -1.0; }
  // Relative to the robot, m (x ahead, y left), where it was last seen on the ground.
  const std::array<double, 2>& ball() const { return ball_m_; }
  bool pose_valid() const { return pose_valid_; }
  const std::array<double, 3>& pose() const { return pose_; }  // m, m, rad (field frame)

  // The same in the units of the SPL's messages: mm and rad.
  std::array<float, 2> ball_mm() const { return {mm(ball_m_[0]), mm(ball_m_[1])}; }
  std::array<float, 3> pose_mm() const { return {mm(pose_[0]), mm(pose_[1]), static_cast<float>(pose_[2])}; }

 private:
  static float mm(double m) { return static_cast<float>(m * 1000); }

  OutputReader inertial_, perception_;
  bool fallen_ = false;
  double ball_seen_at_ = -1;
  std::array<double, 2> ball_m_{};
  bool pose_valid_ = false;
  std::array<double, 3> pose_{};
};

}  // namespace activa::primitives
