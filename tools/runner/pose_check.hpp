// How good the goal-based localisation is (paper 5.2: the robot's pose from the two posts of a
// goal): every fresh estimate Perception publishes is compared with the simulator's true pose
// of the robot, so a behaviour that decides by pose can be judged by how far that pose is off.
// Each comparison goes to the event log as "pose_estimate"; the run's summary gives the spread.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace activa {
class Component;
class Engine;
}  // namespace activa
namespace activa::platform {
class EventLog;
}

namespace activa::tools {

struct PoseErrors {
  std::vector<double> position_m;  // |estimated - true| on the field
  std::vector<double> heading_deg;  // |estimated - true| heading, wrapped to [0, 180]
};

class PoseCheck {
 public:
  // Finds Perception's pose outputs; without them (no Perception) sample() does nothing.
  explicit PoseCheck(const Engine& engine);
  // After a cycle: if Perception processed frame `frame_seq` and estimated a pose from it,
  // compares that with `truth` (x, y m; theta rad) and logs it at time `t` (log may be null).
  // Each frame counts once: an inactive Perception keeps its last outputs.
  void sample(std::uint64_t frame_seq, const Eigen::Vector3d& truth, double t, platform::EventLog* log);
  const PoseErrors& errors() const { return errors_; }

 private:
  const Component* perception_ = nullptr;
  std::uint64_t last_seq_ = 0;
  int fresh_ = -1, valid_ = -1, x_ = -1, y_ = -1, theta_deg_ = -1;
  PoseErrors errors_;
};

}  // namespace activa::tools
