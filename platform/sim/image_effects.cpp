#include "platform/sim/image_effects.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "platform/sim/rng.hpp"

namespace activa::platform::sim {
namespace {
// 2^16 / n: a window's mean by a multiply (a division per byte doubled the blur's cost). Exact
// enough: sums are at most 255 x 200 < 2^16, so the product stays under 2^32.
std::uint32_t reciprocal(int n) { return (1u << 16) / static_cast<std::uint32_t>(n); }
}  // namespace

void MotionBlur::apply(cv::Mat& img, double len_x, double len_y) {
  const int lx = static_cast<int>(std::lround(len_x)), ly = static_cast<int>(std::lround(len_y));
  if (lx < 2 && ly < 2) return;
  img.copyTo(src_);  // same size every frame: no reallocation
  if (lx >= 2) {
    along_x(img, lx);
    if (ly >= 2) img.copyTo(src_);
  }
  if (ly >= 2) along_y(img, ly);
}

// Sliding sums over src_ into img; the window is cut at the image edges (mean of what is inside).
void MotionBlur::along_x(cv::Mat& img, int len) {
  const int w = img.cols, before = len / 2, after = len - 1 - before;
  for (int y = 0; y < img.rows; ++y) {
    const std::uint8_t* s = src_.ptr<std::uint8_t>(y);
    std::uint8_t* d = img.ptr<std::uint8_t>(y);
    int sum[3] = {0, 0, 0}, n = 0;
    for (int x = 0; x < std::min(after, w); ++x, ++n)
      for (int c = 0; c < 3; ++c) sum[c] += s[3 * x + c];
    for (int x = 0; x < w; ++x) {
      if (x + after < w) {
        for (int c = 0; c < 3; ++c) sum[c] += s[3 * (x + after) + c];
        ++n;
      }
      if (x - before - 1 >= 0) {
        for (int c = 0; c < 3; ++c) sum[c] -= s[3 * (x - before - 1) + c];
        --n;
      }
      const std::uint32_t inv = reciprocal(n);
      for (int c = 0; c < 3; ++c) d[3 * x + c] = static_cast<std::uint8_t>((static_cast<std::uint32_t>(sum[c]) * inv + 0x8000u) >> 16);
    }
  }
}

void MotionBlur::along_y(cv::Mat& img, int len) {
  const int h = img.rows, row = img.cols * 3, before = len / 2, after = len - 1 - before;
  sum_.assign(static_cast<std::size_t>(row), 0);
  int n = 0;
  auto add = [&](int y, int sign) {
    const std::uint8_t* s = src_.ptr<std::uint8_t>(y);
    for (int i = 0; i < row; ++i) sum_[i] += sign * s[i];
    n += sign;
  };
  for (int y = 0; y < std::min(after, h); ++y) add(y, 1);
  for (int y = 0; y < h; ++y) {
    if (y + after < h) add(y + after, 1);
    if (y - before - 1 >= 0) add(y - before - 1, -1);
    std::uint8_t* d = img.ptr<std::uint8_t>(y);
    const std::uint32_t inv = reciprocal(n);
    for (int i = 0; i < row; ++i) d[i] = static_cast<std::uint8_t>((static_cast<std::uint32_t>(sum_[i]) * inv + 0x8000u) >> 16);
  }
}

Eigen::Vector3d angular_velocity(const Eigen::Matrix3d& before, const Eigen::Matrix3d& now, double dt) {
  if (dt <= 0) return Eigen::Vector3d::Zero();
  const Eigen::AngleAxisd turn(before.transpose() * now);  // in the camera's own axes
  return turn.axis() * (turn.angle() / dt);
}

void vignetting_map(int width, int height, double corner, std::vector<float>& out) {
  out.resize(static_cast<std::size_t>(width) * height);
  const double cx = width / 2.0, cy = height / 2.0, r2max = cx * cx + cy * cy;
  const double k = (1.0 / std::sqrt(std::max(corner, 1e-3)) - 1.0) / r2max;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, q = 1.0 + k * (dx * dx + dy * dy);
      out[static_cast<std::size_t>(y) * width + x] = static_cast<float>(1.0 / (q * q));
    }
}

Drift::Drift(std::uint64_t seed, double exposure, double white_balance, double period)
    : exposure_(exposure), white_balance_(white_balance) {
  Rng rng(seed ^ 0xD81F7ull);
  for (int k = 0; k < 6; ++k) {
    // Periods between the configured one and a third of it: slow against a frame, many in a match.
    const double p = period * (1.0 / 3.0 + (2.0 / 3.0) * rng.uniform());
    omega_[k] = 2 * std::numbers::pi / p;
    phase_[k] = 2 * std::numbers::pi * rng.uniform();
  }
}

double Drift::wave(int k, double t) const {
  return 0.6 * std::sin(omega_[k] * t + phase_[k]) + 0.4 * std::sin(omega_[k + 1] * 2.3 * t + phase_[k + 1]);
}

double Drift::exposure(double t) const { return 1.0 + exposure_ * wave(0, t); }
double Drift::u(double t) const { return white_balance_ * wave(2, t); }
double Drift::v(double t) const { return white_balance_ * wave(4, t); }

}  // namespace activa::platform::sim
