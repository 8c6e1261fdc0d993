#include "tools/manager/joint_panel.hpp"

#include <algorithm>
#include <chrono>

#include "platform/sim/sim_robot.hpp"

namespace activa::manager {

namespace {
std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

JointPanel::JointPanel(platform::Robot& robot, platform::sim::SimRobot* hand, std::vector<std::string> joints)
    : robot_(robot), hand_(hand), joints_(std::move(joints)) {
  // Both buffers hold every name once, so a publish only writes numbers.
  for (const auto& j : joints_) readings_.back().push_back({j, robot.joint_angle(j), robot.stiffness(j)});
  readings_.publish();
  for (const auto& j : joints_) readings_.back().push_back({j, 0, 1});
}

bool JointPanel::has(const std::string& joint) const { return std::find(joints_.begin(), joints_.end(), joint) != joints_.end(); }

void JointPanel::publish() {
  if (now_ns() > wanted_until_.load(std::memory_order_relaxed)) return;
  auto& b = readings_.back();
  for (auto& r : b) {
    r.angle = robot_.joint_angle(r.joint);
    r.stiffness = robot_.stiffness(r.joint);
  }
  if (readings_.publish()) {
    std::lock_guard<std::mutex> lock(wake_mutex_);
    wake_.notify_all();
  }
}

bool JointPanel::set_stiffness(const std::string& joint, double stiffness) {
  if (!has(joint) || !robot_.set_stiffness(joint, stiffness)) return false;
  if (stiffness < 1 && std::find(softened_.begin(), softened_.end(), joint) == softened_.end()) softened_.push_back(joint);
  return true;
}

void JointPanel::restore() {
  for (const auto& j : softened_) robot_.set_stiffness(j, 1.0);
  softened_.clear();
}

bool JointPanel::move_by_hand(const std::string& joint, double angle) {
  return hand_ && has(joint) && hand_->move_by_hand(joint, angle);
}

bool JointPanel::read(std::vector<JointReading>& out, int wait_ms) {
  wanted_until_.store(now_ns() + kWantedNs, std::memory_order_relaxed);
  const std::uint64_t from = readings_.version();
  std::unique_lock<std::mutex> lock(wake_mutex_);
  const bool fresh = wake_.wait_for(lock, std::chrono::milliseconds(wait_ms), [&] { return readings_.version() > from; });
  lock.unlock();
  readings_.read([&](const std::vector<JointReading>& r) { out = r; });
  return fresh;
}

}  // namespace activa::manager
