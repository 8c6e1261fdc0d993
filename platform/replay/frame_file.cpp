#include "platform/replay/frame_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "platform/yuv.hpp"

namespace activa::platform {

Frame rgb_to_frame(const std::uint8_t* rgb, int width, int height) {
  Frame f;
  f.width = width;
  f.height = height;
  f.yuyv.resize(static_cast<std::size_t>(width) * height * 2);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x + 1 < width; x += 2) {
      const std::uint8_t* p = rgb + (static_cast<std::size_t>(y) * width + x) * 3;
      const Yuv a = rgb_to_yuv({p[0], p[1], p[2]});
      const Yuv b = rgb_to_yuv({p[3], p[4], p[5]});
      std::uint8_t* q = f.yuyv.data() + (static_cast<std::size_t>(y) * width + x) * 2;
      q[0] = a.y;
      q[1] = static_cast<std::uint8_t>((a.u + b.u + 1) / 2);
      q[2] = b.y;
      q[3] = static_cast<std::uint8_t>((a.v + b.v + 1) / 2);
    }
  }
  return f;
}

namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

Result<Frame> refused(const std::string& path, std::string msg) {
  return Result<Frame>::failure(error_at({path, 0, 0}, std::move(msg), "frame"));
}

Result<Frame> read_image(const std::string& path) {
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return refused(path, std::string("cannot decode image: ") + e.what());
  }
  if (bgr.empty()) return refused(path, "cannot read image (missing, or not a valid PNG/JPEG)");
  // YUYV pairs pixels: an odd last column has no partner and is dropped.
  if (bgr.cols % 2) bgr = bgr.colRange(0, bgr.cols - 1).clone();
  if (bgr.cols == 0) return refused(path, "image is narrower than one YUYV pixel pair");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return Result<Frame>{rgb_to_frame(rgb.ptr<std::uint8_t>(0), rgb.cols, rgb.rows), {}};
}

Result<Frame> read_raw(const std::string& path, int width, int height, std::uintmax_t size) {
  if (width <= 0 || height <= 0 || width % 2)
    return refused(path, "raw YUYV needs an even width and a height (--size WxH), got " + std::to_string(width) + "x" +
                             std::to_string(height));
  const std::size_t want = static_cast<std::size_t>(width) * height * 2;
  if (size != want)
    return refused(path, std::to_string(size) + " bytes, but a " + std::to_string(width) + "x" + std::to_string(height) +
                             " YUYV frame has " + std::to_string(want) + (size < want ? " (truncated?)" : " (wrong --size?)"));
  std::ifstream in(path, std::ios::binary);
  if (!in) return refused(path, "cannot open");
  Frame f;
  f.width = width;
  f.height = height;
  f.yuyv.resize(want);
  in.read(reinterpret_cast<char*>(f.yuyv.data()), static_cast<std::streamsize>(want));
  if (!in) return refused(path, "read failed");
  return Result<Frame>{std::move(f), {}};
}

}  // namespace

Result<Frame> read_frame_file(const std::string& path, int width, int height) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) return refused(path, "no such file");
  if (fs::is_directory(st)) return refused(path, "is a folder, not a frame file");
  // A device or a FIFO would be read without end, or wait.
  if (!fs::is_regular_file(st)) return refused(path, "not a regular file (a device, a pipe or a socket cannot be read as a frame)");
  const std::string ext = lower_extension(path);
  if (ext == "png" || ext == "jpg" || ext == "jpeg") return read_image(path);
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return refused(path, "cannot open");
  return read_raw(path, width, height, size);
}

}  // namespace activa::platform
