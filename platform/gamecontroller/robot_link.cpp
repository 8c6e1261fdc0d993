#include "platform/gamecontroller/robot_link.hpp"

#include <algorithm>
#include <chrono>

namespace activa::gamecontroller {

RobotLink::RobotLink(LinkConfig config) : config_(config) {}

RobotLink::~RobotLink() { stop(); }

std::string RobotLink::open() { return socket_.open(config_.listen); }

void RobotLink::poll(double now) {
  std::array<std::uint8_t, 512> buffer{};
  ReceiveCounts counts;
  std::optional<ControlMessage> latest;
  while (const auto d = socket_.receive(buffer)) {
    if (d->size > buffer.size()) {
      counts.count(Rejection::WrongSize);
      continue;
    }
    if (auto m = accept_control(std::span(buffer.data(), d->size), config_.team_number, counts)) {
      latest = *m;
      sender_ = d->from;
    }
  }
  if (latest) {
    if (!heard_ || now - last_heard_ > config_.silence_s) next_answer_ = now;  // (re)connected: answer at once
    heard_ = true;
    last_heard_ = now;
  }
  const bool connected = heard_ && now - last_heard_ <= config_.silence_s;
  connected_ = connected;
  {
    const std::lock_guard lock(mutex_);
    LinkView& v = shared_;
    v.counts += counts;
    if (latest) {
      v.message = *latest;
      v.gamecontroller = sender_;
    }
    v.connected = connected;
  }
  if (connected && now >= next_answer_) answer(now);
}

void RobotLink::answer(double now) {
  ReturnMessage m;
  m.player_number = config_.player_number;
  m.team_number = config_.team_number;
  {
    const std::lock_guard lock(mutex_);
    m.fallen = report_.fallen ? 1 : 0;
    m.pose = report_.pose;
    m.ball_age = report_.ball_age;
    m.ball = report_.ball;
  }
  const ReturnBytes bytes = write_return(m);
  const bool sent = socket_.send_to(bytes, {sender_.address, config_.return_port});
  // Keep the phase (about 1 Hz on average) but never send a burst after a stall.
  next_answer_ = std::max(next_answer_ + config_.answer_every_s, now + 0.5 * config_.answer_every_s);
  if (sent) {
    const std::lock_guard lock(mutex_);
    shared_.answers++;
  }
}

void RobotLink::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto now = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    while (!stop_) {
      // Wake for a datagram, for the next answer, or at least every 50 ms to notice stop() and
      // the end of a silence.
      socket_.wait(connected_ ? std::clamp(next_answer_ - now(), 0.001, 0.05) : 0.05);
      poll(now());
    }
  });
}

void RobotLink::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool RobotLink::view(LinkView& out) {
  const std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock) return false;
  out = shared_;
  return true;
}

bool RobotLink::report(const RobotReport& r) {
  const std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock) return false;
  report_ = r;
  return true;
}

}  // namespace activa::gamecontroller
