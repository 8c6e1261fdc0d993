// The one colour conversion between RGB and the camera's YUV (BT.601, full range, as the Nao camera
// and JPEG deliver it): Y in [0, 255], U and V centred on 128.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace activa::platform {

struct Yuv {
  std::uint8_t y = 0, u = 128, v = 128;
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

inline std::uint8_t clamp_byte(double x) {
  return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L));
}

inline Yuv rgb_to_yuv(Rgb c) {
  const double r = c.r, g = c.g, b = c.b;
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  return {clamp_byte(y), clamp_byte(128.0 + 0.564 * (b - y)), clamp_byte(128.0 + 0.713 * (r - y))};
}

inline Rgb yuv_to_rgb(Yuv c) {
  const double y = c.y, u = c.u - 128.0, v = c.v - 128.0;
  return {clamp_byte(y + 1.403 * v), clamp_byte(y - 0.344 * u - 0.714 * v), clamp_byte(y + 1.773 * u)};
}

}  // namespace activa::platform
