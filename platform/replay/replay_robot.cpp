#include "platform/replay/replay_robot.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "platform/kinematics.hpp"
#include "platform/paths.hpp"
#include "platform/replay/frame_file.hpp"

namespace activa::platform {
ReplayRobot::ReplayRobot(ReplayOptions options) : opts_(std::move(options)), selected_(opts_.camera) {
  const std::string path = opts_.robot_config.empty() ? default_robot_config_path() : opts_.robot_config;
  auto cfg = load_robot_config(path);
  if (!cfg) {
    std::string why = cfg.message();
    if (!why.empty()) why.pop_back();  // the catcher ends the line
    throw std::runtime_error(why);
  }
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
    auto read = read_frame_file(current_, opts_.width, opts_.height);
    if (!read) {
      error_ = read.diagnostics.empty() ? current_ + ": error: cannot read the frame" : read.diagnostics.front().str();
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
