// What both of the Renderer's files (renderer.cpp, renderer_figures.cpp) draw with: the sub-pixel
// precision of OpenCV's polygon and ellipse fills, and a config colour as the YUV the image holds.
#pragma once

#include <opencv2/core.hpp>

#include "platform/yuv.hpp"

namespace activa::platform::sim::fill {

inline constexpr int kShift = 4;  // sub-pixel bits of the fills
inline constexpr double kScale = 1 << kShift;

inline cv::Scalar yuv(const Rgb& rgb) {
  const Yuv v = rgb_to_yuv(rgb);
  return cv::Scalar(v.y, v.u, v.v);
}

}  // namespace activa::platform::sim::fill
