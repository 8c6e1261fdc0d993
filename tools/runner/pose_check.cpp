#include "tools/runner/pose_check.hpp"

#include <cmath>
#include <numbers>

#include "engine/core/engine.hpp"
#include "platform/angles.hpp"
#include "platform/event_log.hpp"

namespace activa::tools {
namespace {
double r4(double v) { return std::round(v * 1e4) / 1e4; }
}  // namespace

PoseCheck::PoseCheck(const Engine& engine) {
  const Component* p = engine.find("Perception");
  if (!p) return;
  fresh_ = p->output_index("frame_fresh");
  valid_ = p->output_index("pose_valid");
  x_ = p->output_index("pose_x");
  y_ = p->output_index("pose_y");
  theta_deg_ = p->output_index("pose_theta_deg");
  if (fresh_ >= 0 && valid_ >= 0 && x_ >= 0 && y_ >= 0 && theta_deg_ >= 0) perception_ = p;
}

void PoseCheck::sample(std::uint64_t frame_seq, const Eigen::Vector3d& truth, double t, platform::EventLog* log) {
  if (!perception_ || frame_seq == last_seq_ || perception_->output(fresh_) == 0.0) return;
  last_seq_ = frame_seq;
  if (perception_->output(valid_) == 0.0) return;
  const Eigen::Vector2d at(perception_->output(x_), perception_->output(y_));
  const double theta = platform::radians(perception_->output(theta_deg_));
  const double off_m = (at - truth.head<2>()).norm();
  const double off_deg = platform::degrees(std::abs(std::remainder(theta - truth.z(), 2 * std::numbers::pi)));
  errors_.position_m.push_back(off_m);
  errors_.heading_deg.push_back(off_deg);
  if (log) {
    log->log_at(t, "pose_estimate",
                {{"x", r4(at.x())},
                 {"y", r4(at.y())},
                 {"theta", r4(theta)},
                 {"true_x", r4(truth.x())},
                 {"true_y", r4(truth.y())},
                 {"true_theta", r4(truth.z())},
                 {"error_m", r4(off_m)},
                 {"error_deg", r4(off_deg)}});
  }
}

}  // namespace activa::tools
