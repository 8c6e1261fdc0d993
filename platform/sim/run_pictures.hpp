// Top-down pictures of a run for people: the field, the robots with their heading, the ball,
// and the trails behind them. Samples come from the simulator (ground truth) or a log.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "platform/sim/sim_params.hpp"
#include "platform/sim/field_geometry.hpp"

namespace activa::platform {

struct ReplaySample {
  double t = 0.0;
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();  // x, y, theta
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  bool fallen = false;
  std::vector<Eigen::Vector3d> others;  // other robots' poses
};

class Replay {
 public:
  Replay(const FieldConfig& field, const SimParams& sim, double px_per_m = 100.0);

  void add(ReplaySample s) { samples_.push_back(std::move(s)); }
  const std::vector<ReplaySample>& samples() const { return samples_; }

  // The field with the trails up to sample `upto` and the state at that sample.
  cv::Mat draw(std::size_t upto) const;
  cv::Mat draw_last() const { return draw(samples_.empty() ? 0 : samples_.size() - 1); }
  bool write_frame(const std::string& png_path) const;    // the latest state
  bool write_summary(const std::string& png_path) const;  // the whole run

 private:
  cv::Point to_px(const Eigen::Vector2d& p) const;
  void draw_field(cv::Mat& img) const;

  sim::FieldGeometry geom_;
  SimParams sim_;
  double scale_;
  cv::Size size_;
  std::vector<ReplaySample> samples_;
};

}  // namespace activa::platform
