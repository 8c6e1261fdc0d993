// The engine host: one Engine with every registered component, the behaviour files it plays
// (hot-reloaded) and a backend's Robot, stepped together on the backend's time. Every way of
// running activa -- the simulator, logged frames, later the robot itself -- runs through a host,
// so whatever attaches to a running engine (the run's log and statistics, a test's probe, the
// Manager server) attaches here, the same way for every backend.
//
// One cycle: staged behaviour files are swapped in, the engine runs one cycle at the backend's
// time, then the cycle hooks run, in the order they were added. The hooks are the cycle
// boundary, the one place where anything from outside the control loop may touch the engine
// (apply queued commands, take and publish a snapshot): what they change takes effect in the
// next cycle, and nothing else in the host waits for them.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/engine.hpp"
#include "engine/core/introspection.hpp"
#include "engine/files/diagnostic.hpp"
#include "engine/language/behavior_library.hpp"

namespace activa {
class BehaviorLibrary;
}
namespace activa::platform {
class Robot;
}
namespace activa::platform::sim {
class Simulator;
}
namespace activa::manager {
class ManagerSession;
struct ManagerOptions;
}  // namespace activa::manager

namespace activa::tools {

class EngineHost {
 public:
  explicit EngineHost(EngineOptions options = {});
  ~EngineHost();  // stops what it started, while its services still exist
  EngineHost(const EngineHost&) = delete;
  EngineHost& operator=(const EngineHost&) = delete;

  Engine& engine() { return engine_; }
  const Engine& engine() const { return engine_; }
  const Clock& clock() const { return clock_; }

  // Reads, checks and adds behaviour files (folders or files). On errors nothing is added.
  // `lua_limits`: the files' sandboxes (and whether their expressions may run natively).
  Diagnostics load_behaviors(std::vector<std::string> paths, LuaSandbox::Limits lua_limits = {});
  BehaviorLibrary* library() { return library_.get(); }  // null until load_behaviors()
  // Reloads edited behaviour files in a thread of their own; a checked set is swapped in at the
  // start of the next cycle. `report` gets every reload's diagnostics (on that thread).
  void watch_behaviors(std::function<void(const Diagnostics&, bool applied_later)> report);

  // The backend's robot, as the engine's Robot service. Must outlive stop().
  void attach(platform::Robot& robot);
  // From `now` (the backend's time) on, the root holds `c` until stop(). Every component first
  // loads what it needs (Engine::prepare), so the first measured cycles do not pay for it.
  void start(Component& c, Nanos now);
  // Releases what start() activated, so every on_stop still has its robot.
  void stop();
  bool started() const { return !started_.empty(); }

  // One cycle at `now` (the backend's time), then the cycle hooks.
  void cycle(Nanos now);
  std::uint64_t cycles() const { return engine_.cycles(); }
  // CPU of this thread in the last engine cycle (the behaviour files' swap and the hooks not
  // included): what a cycle budget is about, unlike wall time on a shared machine.
  Nanos last_cycle_cpu() const { return last_cpu_; }

  using CycleHook = std::function<void(EngineHost&)>;
  void add_cycle_hook(CycleHook hook) { hooks_.push_back(std::move(hook)); }

  // The Manager (docs/manager-api.md) on this host, whatever the backend: after attach() and
  // start(), it serves the engine, the behaviour files, the attached robot's cameras and, given
  // one, the simulator's controls; its commands apply and its state is published at each cycle
  // boundary (a cycle hook). Null, with `error`, if it cannot listen; `note` says what a person
  // should know (a port in use was replaced, a non-loopback address). It stops before the host.
  manager::ManagerSession* serve_manager(const manager::ManagerOptions& options, platform::sim::Simulator* simulator,
                                         const std::string& backend, std::string& error, std::string& note);
  manager::ManagerSession* manager() { return manager_.get(); }
  void close_manager();  // its server stops and its holds go (before the robot does)

  // The engine as data (activation tree, ports, statistics), taken now into storage the host
  // reuses; valid until the next call. Call it on the loop's thread (a cycle hook).
  const Snapshot& snapshot();

 private:
  SimClock clock_;  // set to the backend's time before each cycle
  Engine engine_;
  std::unique_ptr<BehaviorLibrary> library_;
  std::vector<Component*> started_;
  std::vector<CycleHook> hooks_;
  Snapshot snapshot_;
  Nanos last_cpu_ = 0;
  std::unique_ptr<manager::ManagerSession> manager_;  // last: it goes first
  bool hooked_ = false;
};

}  // namespace activa::tools
