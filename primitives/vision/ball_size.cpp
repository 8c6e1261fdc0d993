#include "primitives/vision/ball_size.hpp"

#include <algorithm>

#include "primitives/vision/geometry.hpp"

namespace activa::perception {

double min_ball_diameter(double row, double carpet_top, const DetectorParams& p) {
  const double h = p.ball_camera_height - kBallRadius;
  if (h <= 0) return 0;
  // Rows of a log that kept every second row are twice as tall, but the law is a ratio of row
  // distances, so it holds in any image's own rows.
  return p.ball_min_size_ratio * 2 * kBallRadius * std::max(0.0, row - carpet_top) / h;
}

double blob_diameter_rows(const Blob& b, double pixel_aspect) {
  return std::max(b.width() / pixel_aspect, static_cast<double>(b.height()));
}

}  // namespace activa::perception
