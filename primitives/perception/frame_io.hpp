// Reading logged camera frames for replay, calibration and tests: raw YUYV files of a given
// size, or PNG/JPEG images converted to YUYV (BT.601, chroma averaged over each pixel pair).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "primitives/perception/image.hpp"

namespace activa::perception {

struct YuyvImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data;
  YuyvView view() const { return {data.data(), width, height}; }
};

// The replay backend's reader (platform::read_frame_file). `.yuyv` (or any other extension):
// raw bytes, width x height required and checked against the file size. `.png`, `.jpg`, `.jpeg`: decoded, width/height ignored (0 = any). On failure
// nullopt and `error` = "file: message".
std::optional<YuyvImage> load_frame(const std::string& path, int width, int height, std::string& error);

// RGB (interleaved, 3 bytes a pixel) to YUYV; width must be even.
YuyvImage rgb_to_yuyv(const std::uint8_t* rgb, int width, int height);

}  // namespace activa::perception
