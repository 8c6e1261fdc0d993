// The robot's end of the GameController link: receives control messages (UDP 3838, broadcast),
// keeps the last one of our game, and answers the sender on 3939 about once a second with the
// robot's status, only while control messages keep coming (none for 2 s: silent, and the robot
// falls back to its own state).
//
// Two sides. The network side is poll(now): non-blocking, called either by the link's own thread
// (start(), monotonic clock: a real robot) or by a control loop on its own schedule (simulated
// time: the simulator and the tests, deterministic and without sleeps). The loop side is view()
// and report(): they only try the lock and never wait, so the control loop never waits on the
// network; the network side holds the lock only to copy a few hundred bytes.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "platform/gamecontroller/messages.hpp"
#include "platform/gamecontroller/udp_socket.hpp"

namespace activa::gamecontroller {

struct LinkConfig {
  std::uint8_t team_number = 0;
  std::uint8_t player_number = 1;
  Endpoint listen{0, kControlPort};  // 0.0.0.0:3838: every interface, broadcasts included
  std::uint16_t return_port = kReturnPort;
  double answer_every_s = 1.0;
  double silence_s = 2.0;  // no control message for this long: disconnected
};

// The robot's status as the return message carries it (mm, rad, s).
struct RobotReport {
  bool fallen = false;
  std::array<float, 3> pose{};
  float ball_age = -1;
  std::array<float, 2> ball{};
};

// What the network side hands the control loop.
struct LinkView {
  bool connected = false;        // a control message of our game within silence_s
  ControlMessage message;        // the last one accepted (meaningful once accepted > 0)
  ReceiveCounts counts;          // accepted and ignored datagrams
  std::uint64_t answers = 0;     // return messages sent
  Endpoint gamecontroller;       // sender of the last accepted message
};

class RobotLink {
 public:
  explicit RobotLink(LinkConfig config);
  ~RobotLink();  // stops the thread if it runs
  RobotLink(const RobotLink&) = delete;
  RobotLink& operator=(const RobotLink&) = delete;

  const LinkConfig& config() const { return config_; }
  // Binds the socket; an empty string or what went wrong.
  std::string open();
  Endpoint local() const { return socket_.local(); }

  // Network side. Reads every waiting datagram and sends the return message when one is due.
  // `now` is in seconds on any clock that only moves forward; call from one thread only.
  void poll(double now);
  // Network side: blocks until a datagram is waiting or `timeout_s` passed; true if one is.
  // A simulated run calls it after its GameController sent, so that the packet is read in this
  // cycle even when the kernel hands loopback delivery to a busy softirq thread.
  bool wait(double timeout_s) const { return socket_.wait(timeout_s); }
  // The network side on a thread of its own, on the monotonic clock, until stop().
  void start();
  void stop();
  bool running() const { return thread_.joinable(); }

  // Loop side; never blocks. False when the network side held the lock at that instant: `out`
  // keeps what it had (the previous view), and the next cycle tries again.
  bool view(LinkView& out);
  bool report(const RobotReport& r);

 private:
  void answer(double now);

  const LinkConfig config_;
  UdpSocket socket_;
  std::thread thread_;
  std::atomic<bool> stop_{false};

  std::mutex mutex_;  // guards shared_ and report_
  LinkView shared_;
  RobotReport report_;

  // Network side only.
  bool heard_ = false;
  bool connected_ = false;
  double last_heard_ = 0;
  double next_answer_ = 0;
  Endpoint sender_;
};

}  // namespace activa::gamecontroller
