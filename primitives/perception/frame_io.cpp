#include "primitives/perception/frame_io.hpp"

#include "platform/replay_robot.hpp"

namespace activa::perception {

YuyvImage rgb_to_yuyv(const std::uint8_t* rgb, int width, int height) {
  YuyvImage out;
  out.width = width;
  out.height = height;
  out.data.resize(static_cast<std::size_t>(width) * height * 2);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x + 1 < width; x += 2) {
      const std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * width + x) * 3;
      const Yuv a = rgb_to_yuv({p[0], p[1], p[2]});
      const Yuv b = rgb_to_yuv({p[3], p[4], p[5]});
      std::uint8_t* q = out.data.data() + (static_cast<std::size_t>(y) * width + x) * 2;
      q[0] = a.y;
      q[1] = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
      q[2] = b.y;
      q[3] = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
    }
  }
  return out;
}

// The replay backend's reader, so calibration, tests and replayed Perception decode a file
// identically (one conversion, one set of messages).
std::optional<YuyvImage> load_frame(const std::string& path, int width, int height, std::string& error) {
  auto f = platform::read_frame_file(path, width, height, error);
  if (!f) return std::nullopt;
  YuyvImage img;
  img.width = f->width;
  img.height = f->height;
  img.data = std::move(f->yuyv);
  return img;
}

}  // namespace activa::perception
