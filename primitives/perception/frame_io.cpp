#include "primitives/perception/frame_io.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <fstream>

namespace activa::perception {
namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return {};
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

}  // namespace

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

std::optional<YuyvImage> load_frame(const std::string& path, int width, int height, std::string& error) {
  const std::string ext = lower_extension(path);
  if (ext == "png" || ext == "jpg" || ext == "jpeg") {
    cv::Mat bgr;
    try {
      bgr = cv::imread(path, cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
      error = path + ": cannot decode image: " + e.what();
      return std::nullopt;
    }
    if (bgr.empty()) {
      error = path + ": cannot read image (missing or not a PNG/JPEG)";
      return std::nullopt;
    }
    if (bgr.cols % 2) bgr = bgr.colRange(0, bgr.cols - 1).clone();
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb_to_yuyv(rgb.ptr<std::uint8_t>(), rgb.cols, rgb.rows);
  }
  if (width <= 0 || height <= 0 || width % 2) {
    error = path + ": raw YUYV needs an even width and a height (--size WxH), got " + std::to_string(width) + "x" +
            std::to_string(height);
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    error = path + ": cannot open";
    return std::nullopt;
  }
  const auto size = static_cast<std::size_t>(in.tellg());
  YuyvImage img;
  img.width = width;
  img.height = height;
  if (size != img.view().bytes()) {
    error = path + ": " + std::to_string(size) + " bytes, but a " + std::to_string(width) + "x" +
            std::to_string(height) + " YUYV frame has " + std::to_string(img.view().bytes());
    return std::nullopt;
  }
  img.data.resize(size);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(img.data.data()), static_cast<std::streamsize>(size));
  if (!in) {
    error = path + ": read failed";
    return std::nullopt;
  }
  return img;
}

}  // namespace activa::perception
