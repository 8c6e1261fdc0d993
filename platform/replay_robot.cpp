#include "platform/replay_robot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "platform/kinematics.hpp"

namespace activa::platform {
namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::optional<Frame> read_image(const std::string& path, std::string& error) {
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    error = path + ": cannot decode image: " + e.what();
    return std::nullopt;
  }
  if (bgr.empty()) {
    error = path + ": cannot read image (missing, or not a valid PNG/JPEG)";
    return std::nullopt;
  }
  // YUYV pairs pixels: an odd last column has no partner and is dropped.
  if (bgr.cols % 2) bgr = bgr.colRange(0, bgr.cols - 1).clone();
  if (bgr.cols == 0) {
    error = path + ": image is narrower than one YUYV pixel pair";
    return std::nullopt;
  }
  Frame f;
  f.width = bgr.cols;
  f.height = bgr.rows;
  f.yuyv.resize(static_cast<std::size_t>(f.width) * f.height * 2);
  for (int y = 0; y < f.height; ++y) {
    const auto* row = bgr.ptr<cv::Vec3b>(y);
    std::uint8_t* q = f.yuyv.data() + static_cast<std::size_t>(y) * f.width * 2;
    for (int x = 0; x < f.width; x += 2, q += 4) {
      const auto a = rgb_to_yuv({row[x][2], row[x][1], row[x][0]});
      const auto b = rgb_to_yuv({row[x + 1][2], row[x + 1][1], row[x + 1][0]});
      q[0] = a[0];
      q[1] = static_cast<std::uint8_t>((a[1] + b[1] + 1) / 2);
      q[2] = b[0];
      q[3] = static_cast<std::uint8_t>((a[2] + b[2] + 1) / 2);
    }
  }
  return f;
}

std::optional<Frame> read_raw(const std::string& path, int width, int height, std::string& error) {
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
  const std::size_t want = static_cast<std::size_t>(width) * height * 2;
  if (size != want) {
    error = path + ": " + std::to_string(size) + " bytes, but a " + std::to_string(width) + "x" +
            std::to_string(height) + " YUYV frame has " + std::to_string(want) +
            (size < want ? " (truncated?)" : " (wrong --size?)");
    return std::nullopt;
  }
  Frame f;
  f.width = width;
  f.height = height;
  f.yuyv.resize(size);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(f.yuyv.data()), static_cast<std::streamsize>(size));
  if (!in) {
    error = path + ": read failed";
    return std::nullopt;
  }
  return f;
}

}  // namespace

std::optional<Frame> read_frame_file(const std::string& path, int width, int height, std::string& error) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st)) {
    error = path + ": no such file";
    return std::nullopt;
  }
  if (std::filesystem::is_directory(st)) {
    error = path + ": is a folder, not a frame file";
    return std::nullopt;
  }
  const std::string ext = lower_extension(path);
  if (ext == "png" || ext == "jpg" || ext == "jpeg") return read_image(path, error);
  return read_raw(path, width, height, error);
}

ReplayRobot::ReplayRobot(ReplayOptions options) : opts_(std::move(options)), selected_(opts_.camera) {
  const std::string path = opts_.robot_config.empty() ? default_robot_config_path() : opts_.robot_config;
  auto cfg = load_robot_config(path);
  if (!cfg) throw std::runtime_error(cfg.message().empty() ? path + ": cannot load robot config" : cfg.message());
  cfg_ = *cfg.value;
  torso_height_ = standing_torso_height(cfg_);
  if (!(opts_.fps > 0)) opts_.fps = cfg_.fps;
  target_yaw_ = opts_.head_yaw;
  target_pitch_ = opts_.head_pitch;
  if (opts_.cache) cache_.resize(opts_.files.size());
}

bool ReplayRobot::advance() {
  error_.clear();
  if (done()) return false;
  const std::size_t i = next_++ % opts_.files.size();
  current_ = opts_.files[i];
  if (next_ > 1) t_ += 1.0 / opts_.fps;  // the first frame is exposed at t = 0
  Frame* f = opts_.cache && cache_[i] ? &*cache_[i] : nullptr;
  if (!f) {
    auto read = read_frame_file(current_, opts_.width, opts_.height, error_);
    if (!read) {
      current_frame_ = nullptr;  // a bad file shows nothing rather than the previous image again
      return false;
    }
    f = opts_.cache ? &cache_[i].emplace(std::move(*read)) : &(frame_ = std::move(*read));
  }
  f->seq = ++seq_;
  f->stamp = t_;
  f->camera = opts_.camera;
  current_frame_ = f;
  ++delivered_;
  return true;
}

void ReplayRobot::select_camera(CameraId id) {
  if (id != selected_) ++switches_;
  selected_ = id;
}

// Only the camera that took the log has images; the other one never delivers (Robot contract:
// nullptr until a frame from the selected camera arrived).
const Frame* ReplayRobot::latest_frame() const {
  return selected_ == opts_.camera ? current_frame_ : nullptr;
}

void ReplayRobot::set_head_target(double yaw, double pitch) {
  target_yaw_ = yaw;
  target_pitch_ = pitch;
}

HeadState ReplayRobot::head() const {
  HeadState h;
  h.yaw = opts_.head_yaw;  // the head does not move: the logged images fix where it looked
  h.pitch = opts_.head_pitch;
  if (auto it = cfg_.joints.find("HeadYaw"); it != cfg_.joints.end()) h.yaw_range = it->second;
  if (auto it = cfg_.joints.find("HeadPitch"); it != cfg_.joints.end()) h.pitch_range = it->second;
  return h;
}

void ReplayRobot::walk(const WalkCommand& cmd) {
  walk_ = cmd;
  walking_ = true;
}

void ReplayRobot::stop_walk() {
  walk_ = {};
  walking_ = false;
}

// A movement is recorded and reported finished at once: a replay has no body to move.
void ReplayRobot::play(const JointSequence& seq) {
  played_.push_back(seq.name);
  walk_ = {};
  walking_ = false;
  movement_.id++;
  movement_.playing = false;
  movement_.progress = 1.0;
  movement_.done = true;
}

double ReplayRobot::joint_angle(const std::string& joint) const {
  if (joint == "HeadYaw") return opts_.head_yaw;
  if (joint == "HeadPitch") return opts_.head_pitch;
  auto it = cfg_.standing.find(joint);
  return it == cfg_.standing.end() ? 0.0 : it->second;
}

Eigen::Isometry3d ReplayRobot::camera_pose(CameraId id) const {
  return platform::camera_pose(cfg_, id, opts_.head_yaw, opts_.head_pitch, TorsoPose{torso_height_, 0.0, 0.0});
}

}  // namespace activa::platform
