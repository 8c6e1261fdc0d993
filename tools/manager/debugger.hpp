// Behaviour debugging from the Manager: breakpoints on entering a state, which pause the
// engine (the loop stops between cycles), single cycles from there, and the heartbeat that
// keeps them. As in Groot2, a robot is never left frozen: once no client has been heard from
// for `timeout` (5 s), every breakpoint is removed and the engine plays on.
//
// Changes come as commands the loop runs at a cycle boundary (through the channel), so the
// state is the loop's own; readers get it as published after every cycle. Only the heartbeat
// crosses threads directly (an atomic time).
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/published.hpp"

namespace activa::manager {

struct Breakpoint {
  std::string component, state;
  bool operator==(const Breakpoint&) const = default;
};

struct DebugStatus {
  std::vector<Breakpoint> breakpoints;
  bool paused = false;
  bool hit = false;  // paused by a breakpoint (not by a pause command)
  Breakpoint at;     // the breakpoint that paused it
  std::uint64_t hit_cycle = 0;
  int steps_left = 0;
};

nlohmann::json debug_json(const DebugStatus& s);

// Now on the steady clock, ns: the heartbeat's time.
std::int64_t steady_now_ns();

class Debugger {
 public:
  static constexpr std::int64_t kDefaultTimeoutNs = 5'000'000'000;
  explicit Debugger(std::int64_t timeout_ns = kDefaultTimeoutNs) : timeout_ns_(timeout_ns) {}

  // ---- Any thread ----
  // A client showed it is there (a live stream that delivers, a heartbeat, a debug command),
  // at `now` on a steady clock (ns).
  void heard(std::int64_t now) { last_heard_.store(now, std::memory_order_relaxed); }
  DebugStatus status() const;

  // ---- Control loop (commands run at a cycle boundary) ----
  void add(const Breakpoint& b);
  void remove(const Breakpoint& b);
  void clear();     // every breakpoint, and resumes
  void pause();
  void resume();
  void step(int cycles);  // from a pause: lets `cycles` cycles run, then stays paused
  // A machine entered a state during cycle `cycle`: pauses after it if a breakpoint says so
  // (and returns true).
  bool entered(const std::string& component, const std::string& state, std::uint64_t cycle);
  // Before a cycle: Run, Step (one cycle from a pause) or Hold (skip it, stay paused).
  enum class Gate { Run, Step, Hold };
  Gate gate();
  // Releases everything if breakpoints or a pause are kept and nobody was heard from for the
  // time-out. True if it did.
  bool expire(std::int64_t now);
  void publish();  // after the cycle

 private:
  std::int64_t timeout_ns_;
  std::atomic<std::int64_t> last_heard_{0};
  DebugStatus state_;  // the loop's
  std::uint64_t changes_ = 0, shown_ = ~std::uint64_t{0};  // published only when it changed
  Published<DebugStatus> published_;
};

}  // namespace activa::manager
