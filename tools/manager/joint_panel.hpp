// The joints as the fixed-movement tool reads and softens them (paper 6.3: "we can turn off a
// single joint and move it manually to the desired position, and then get that position"): each
// joint's angle and stiffness, published by the loop while a client wants them, and the commands
// that turn a joint's stiffness off or on and -- in the simulator, where no person's hand is --
// move a limp joint by hand.
//
// Threads: publish(), set_stiffness() and move_by_hand() on the control loop (the latter two are
// posted as commands); want() and read() on any thread.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/published.hpp"

namespace activa::platform {
class Robot;
}
namespace activa::platform::sim {
class SimRobot;
}

namespace activa::manager {

struct JointReading {
  std::string joint;
  double angle = 0;      // radians, where the joint is
  double stiffness = 1;  // [0, 1]
};

class JointPanel {
 public:
  // `joints`: the robot's joint names; `hand`: the simulated robot, if any (moving by hand).
  JointPanel(platform::Robot& robot, platform::sim::SimRobot* hand, std::vector<std::string> joints);

  // ---- Control loop ----
  void publish();  // at a boundary: only while a client asked in the last kWantedNs
  bool set_stiffness(const std::string& joint, double stiffness);
  bool move_by_hand(const std::string& joint, double angle);
  // Every joint this panel softened back to stiffness 1: the Manager leaves nothing behind.
  void restore();

  // ---- Any thread ----
  bool can_move_by_hand() const { return hand_ != nullptr; }
  bool has(const std::string& joint) const;
  // Readings newer than the call, waiting up to `wait_ms` for the loop; false if none came.
  bool read(std::vector<JointReading>& out, int wait_ms);

  static constexpr std::int64_t kWantedNs = 5'000'000'000;

 private:
  platform::Robot& robot_;
  platform::sim::SimRobot* hand_;
  std::vector<std::string> joints_;
  std::vector<std::string> softened_;  // loop thread only
  std::atomic<std::int64_t> wanted_until_{0};  // steady clock, ns
  Published<std::vector<JointReading>> readings_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
};

}  // namespace activa::manager
