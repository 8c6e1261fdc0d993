// A non-owning view of one YUYV (YUV422) image: per pixel pair the bytes Y0 U Y1 V, rows packed
// without padding. It is what platform::Frame carries; perception never copies it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "platform/robot.hpp"
#include "platform/yuv.hpp"

namespace activa::perception {

using platform::clamp_byte;
using platform::Rgb;
using platform::rgb_to_yuv;
using platform::Yuv;
using platform::yuv_to_rgb;

struct YuyvView {
  const std::uint8_t* data = nullptr;
  int width = 0;   // pixels; must be even
  int height = 0;

  std::size_t bytes() const { return static_cast<std::size_t>(width) * height * 2; }

  // Empty string if the view can be processed, otherwise why not.
  std::string check(std::size_t available_bytes) const {
    if (data == nullptr) return "no image data";
    if (width <= 0 || height <= 0) return "image size " + std::to_string(width) + "x" + std::to_string(height) + " is empty";
    if (width % 2 != 0) return "YUYV width " + std::to_string(width) + " is odd";
    if (available_bytes != bytes())
      return "YUYV image of " + std::to_string(width) + "x" + std::to_string(height) + " needs " +
             std::to_string(bytes()) + " bytes, got " + std::to_string(available_bytes);
    return {};
  }

  // The YUV value of pixel (x, y); x and y inside the image.
  Yuv at(int x, int y) const {
    const std::uint8_t* p = data + (static_cast<std::size_t>(y) * width + (x & ~1)) * 2;
    return {p[(x & 1) ? 2 : 0], p[1], p[3]};
  }
};

inline YuyvView view_of(const platform::Frame& f) { return {f.yuyv.data(), f.width, f.height}; }

}  // namespace activa::perception
