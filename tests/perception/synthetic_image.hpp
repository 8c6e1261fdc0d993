// Synthetic YUYV test images: fill rectangles and discs with given YUV values.
#pragma once

#include <cstdint>
#include <vector>

#include "primitives/vision/image.hpp"
#include "platform/yuv.hpp"

namespace activa::perception::testing {

struct SyntheticImage {
  int width, height;
  std::vector<std::uint8_t> yuyv;

  SyntheticImage(int w, int h, Yuv background = {0, 128, 128}) : width(w), height(h), yuyv(std::size_t(w) * h * 2) {
    rect(0, 0, w - 1, h - 1, background);
  }
  YuyvView view() const { return {yuyv.data(), width, height}; }

  void set(int x, int y, Yuv c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    std::uint8_t* p = yuyv.data() + (std::size_t(y) * width + (x & ~1)) * 2;
    p[(x & 1) ? 2 : 0] = c.y;
    p[1] = c.u;
    p[3] = c.v;
  }
  void rect(int x0, int y0, int x1, int y1, Yuv c) {  // inclusive
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
  void disc(double cx, double cy, double r, Yuv c) {  // pixel centres within r of (cx, cy)
    for (int y = int(cy - r) - 1; y <= int(cy + r) + 1; ++y)
      for (int x = int(cx - r) - 1; x <= int(cx + r) + 1; ++x)
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) set(x, y, c);
  }
};

// The simulator's colours (platform/config/sim_default.yaml), which calibration/sim.yaml knows.
inline Yuv orange() { return rgb_to_yuv({255, 110, 0}); }
inline Yuv green() { return rgb_to_yuv({40, 140, 40}); }
inline Yuv white() { return rgb_to_yuv({250, 250, 250}); }
inline Yuv yellow() { return rgb_to_yuv({230, 210, 20}); }
inline Yuv blue() { return rgb_to_yuv({40, 170, 240}); }
inline Yuv sky() { return {40, 128, 128}; }  // dark, unclassified background

inline std::string sim_calibration() { return std::string(ACTIVA_SOURCE_DIR) + "/primitives/vision/calibration/sim.yaml"; }

}  // namespace activa::perception::testing
