// Logged camera frames from files, for the replay backend, calibration and tests: raw YUYV files
// of a given size, or PNG/JPEG images converted to YUYV (BT.601, chroma averaged over each pixel
// pair), so every reader decodes a file identically.
#pragma once

#include <cstdint>
#include <string>

#include "engine/files/result.hpp"

#include "platform/robot.hpp"

namespace activa::platform {

// `.png`, `.jpg`, `.jpeg` are decoded (width/height ignored; an odd last column is dropped);
// anything else is raw YUYV of exactly width x height (checked against the file size). Refused
// with one diagnostic, "file: error: message" (a regular file only: never a device or a FIFO).
Result<Frame> read_frame_file(const std::string& path, int width, int height);

// RGB (interleaved, 3 bytes a pixel) to a YUYV frame; width must be even.
Frame rgb_to_frame(const std::uint8_t* rgb, int width, int height);

}  // namespace activa::platform
