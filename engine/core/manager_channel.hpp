// The hand-over between the control loop and the Manager's threads (paper section 6). The
// Manager's threads never touch the engine: they post commands, which the loop applies at the
// start of a cycle, and read the state the loop published at the end of the last one. The loop
// never waits for them: it takes the command queue and publishes the state with try_lock, and
// whatever it cannot take now it takes a cycle later.
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/live_state.hpp"
#include "engine/core/published.hpp"

namespace activa {

class Engine;

struct ManagerCommand {
  enum class Kind { Activate, Deactivate, Override, Release, SetRate, ResetStats, Force, Host };
  Kind kind = Kind::Host;
  std::string component;  // ResetStats: empty for every component; Release: every input if `input` is empty
  std::string input;      // Force: the state to go to
  double value = 0;       // Override: the input's value; SetRate: Hz (<= 0 removes the override)
  std::function<void()> host;  // Host: runs on the control loop (simulator controls, say)
  std::uint64_t id = 0;   // given by post()
};

// Something that happened, for the Manager's live stream: a transition, a diagnostic, a
// reload, a goal, a fall, a command that could not be applied.
struct ManagerEvent {
  std::uint64_t seq = 0;  // given by the channel, from 1, increasing
  std::string type;
  double sim_time = 0;   // schedule clock, seconds
  double wall_time = 0;  // seconds since the epoch
  std::string fields;    // a JSON object
};

class ManagerChannel {
 public:
  static constexpr std::size_t kEventsKept = 512;

  // ---- Any thread ----
  std::uint64_t post(ManagerCommand c);  // the command's id; it applies at the next cycle boundary
  // Copies the last published state into `out`, reusing its storage.
  void read(LiveState& out) const;
  std::uint64_t published() const { return state_.version(); }  // how many states were published
  std::uint64_t last_event() const;  // seq of the newest event, 0 if none
  // Events with seq > `after`, oldest first (at most the last kEventsKept); returns the last seq.
  std::uint64_t events_since(std::uint64_t after, std::vector<ManagerEvent>& out) const;
  // An event from a thread other than the loop's (a reload staged by the file watcher, say).
  void post_event(std::string type, std::string fields_json);

  // ---- Control loop, at a cycle boundary ----
  // Applies the commands posted so far (if no poster holds the queue this instant; otherwise
  // they wait for the next boundary). Returns how many.
  std::size_t apply(Engine& engine);
  // Publishes the engine's state and the events since the last publication (after apply(), so
  // the state shows the commands just applied).
  void publish(const Engine& engine);
  // An event from the loop; no lock taken (handed over with the next publication).
  void event(std::string type, std::string fields_json, double sim_time);

 private:
  void apply_one(Engine& engine, const ManagerCommand& c);
  std::string apply_checked(Engine& engine, const ManagerCommand& c);  // why it failed, empty if it did not
  void store(ManagerEvent e);  // under events_mutex_

  mutable std::mutex queue_mutex_;
  std::vector<ManagerCommand> queue_;
  std::uint64_t next_command_ = 1;
  std::vector<ManagerCommand> applying_;  // loop only
  std::uint64_t last_applied_ = 0;        // loop only

  Published<LiveState> state_;
  std::atomic<double> last_sim_time_{0};  // of the last publication, for events from other threads

  mutable std::mutex events_mutex_;
  std::deque<ManagerEvent> events_;
  std::uint64_t next_event_ = 1;
  std::vector<ManagerEvent> pending_;  // loop only
};

}  // namespace activa
