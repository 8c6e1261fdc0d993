// The image-space effects of camera realism (camera_realism.hpp), applied to the renderer's
// (Y, U, V) image: motion blur, the vignetting map and the slow exposure / white-balance drift.
// Buffers are kept between frames: no heap allocation once the image size is known.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace activa::platform::sim {

// A box blur along x and along y (the image motion of a yaw and of a pitch during the
// exposure), each by its length in pixels; lengths below 2 px leave that direction alone.
class MotionBlur {
 public:
  void apply(cv::Mat& img, double len_x, double len_y);

 private:
  void along_x(cv::Mat& img, int len);
  void along_y(cv::Mat& img, int len);
  cv::Mat src_;
  std::vector<int> sum_;
};

// The camera's turn rate (rad/s, camera axes) between two orientations (world_R_camera) dt apart.
Eigen::Vector3d angular_velocity(const Eigen::Matrix3d& before, const Eigen::Matrix3d& now, double dt);

// Brightness factor per pixel, 1 at the centre and `corner` in the corners, falling like the
// cos^4 law of a lens: (1 + k r^2)^-2 with k chosen for the corner.
void vignetting_map(int width, int height, double corner, std::vector<float>& out);

// Exposure and white balance wandering over a run: sums of two slow sines with seeded phases
// and periods, so bounded by their amplitudes and the same for the same seed.
class Drift {
 public:
  Drift(std::uint64_t seed, double exposure, double white_balance, double period);
  double exposure(double t) const;  // factor in [1 - exposure, 1 + exposure]
  double u(double t) const;         // U shift per unit Y, in [-white_balance, white_balance]
  double v(double t) const;

 private:
  double wave(int k, double t) const;  // in [-1, 1]
  double exposure_ = 0, white_balance_ = 0;
  double omega_[6] = {}, phase_[6] = {};
};

}  // namespace activa::platform::sim
