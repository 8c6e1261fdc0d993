// What a running engine says -- state transitions, activations, run-time diagnostics and
// component errors -- written to the run's event log while there is one, to stderr for the
// person watching, and kept for the run's result. Any backend's run uses it through its host.
#pragma once

#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "engine/language/behavior_events.hpp"

namespace activa::platform {
class EventLog;
}

namespace activa::tools {

class EngineHost;

class RunLog {
 public:
  // Provides the engine's BehaviorEvents and observes its activations and errors. The RunLog
  // must outlive the host (declare it first).
  void attach(EngineHost& host);
  // Not owned; null: only stderr and the result.
  void set_event_log(platform::EventLog* log) { log_ = log; }

  const std::vector<std::string>& transitions() const { return transitions_; }  // "Player: A -> B @ 1.20"
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  platform::EventLog* log_ = nullptr;
  BehaviorEvents events_;
  std::vector<std::string> transitions_;
  Diagnostics diagnostics_;
};

// Says on stderr what a reload of edited behaviour files found (EngineHost::watch_behaviors).
void print_reload(const Diagnostics& d, bool applied_later);

}  // namespace activa::tools
