// The Manager attached to an engine host: the channel, the behaviour files, the camera view,
// the simulator controls (sim backend) and the server, with the few calls the host's control
// loop makes. Whatever runs the engine (the simulator run, a log replay, a robot) gets the
// Manager the same way, on the loop's thread:
//
//   ManagerSession m({engine, &library, &robot, simulator_or_null, "sim"}, options);
//   if (!m.start(error, note)) ...;    // then tell m.url_with_token()
//   host.add_cycle_hook([&](EngineHost&) { m.boundary(); });  // commands in, state out
//   loop: while (!m.may_step()) m.idle();                    // paused: nothing advances
//         host.cycle(now); m.pace();                          // the chosen speed kept
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/manager_channel.hpp"
#include "engine/files/diagnostic.hpp"
#include "engine/language/behavior_events.hpp"
#include "tools/manager/access.hpp"
#include "tools/manager/manager_server.hpp"

namespace activa {
class BehaviorLibrary;
class Component;
class Engine;
}  // namespace activa
namespace activa::platform {
class Robot;
}
namespace activa::platform::sim {
class Simulator;
}
namespace activa::primitives {
class MotionLibrary;
}
namespace activa::perception {
class CalibrationSwap;
}

namespace activa::manager {

class BehaviorStore;
class CalibrationSession;
class CameraPanel;
class Debugger;
class FrameTap;
class GamePanel;
class JointPanel;
class MovementStore;
class MovementTrial;
class SimPanel;

struct ManagerOptions {
  ListenAddress listen;       // 127.0.0.1:7070; off: no Manager
  std::string token;          // empty: a random one (or read from token_file)
  std::string token_file;
  double speed = 0;           // simulator pace at the start, times real time; 0: as fast as it goes
  double heartbeat_s = 5;     // breakpoints and a pause are released when no client was heard for this long
  ServerOptions server;       // limits and time-outs (listen and token are taken from above)
  std::string calibration_dir;  // where the colour calibration session saves; empty: no saving
  std::string camera_settings_file;  // where the camera settings' Save writes; empty: no saving
};

// The host's parts, on the control loop's thread. Everything but the engine is optional.
struct ManagedEngine {
  Engine& engine;
  BehaviorLibrary* library = nullptr;
  platform::Robot* robot = nullptr;
  platform::sim::Simulator* simulator = nullptr;
  std::string backend = "sim";
};

class ManagerSession {
 public:
  ManagerSession(const ManagedEngine& host, ManagerOptions options);
  ~ManagerSession();

  // Publishes a first state and starts serving. False with `error` if it cannot; `note` says
  // what a person should know (a port in use was replaced, a non-loopback address).
  bool start(std::string& error, std::string& note);
  std::string url() const;
  std::string url_with_token() const;
  const std::string& token() const;
  int port() const;

  // ---- Control loop ----
  // At a cycle boundary (the host's cycle hook): applies the Manager's commands, then publishes
  // the state, the camera frames and the world truth, and tells reloads, goals and falls.
  void boundary();
  // False while the simulator is paused or the engine stands at a breakpoint or an engine
  // pause: the backend's loop advances neither the simulator nor the engine, and calls idle()
  // instead. A single step lets one cycle through; no client heard from for heartbeat_s
  // releases every breakpoint and the engine pause first.
  bool may_step();
  void idle();  // a boundary, then a short wait (wall clock)
  void pace();  // keeps the simulator at the chosen speed
  void event(const std::string& type, const nlohmann::json& fields);

  // ---- Any thread ----
  void reload_report(const Diagnostics& d);  // a reload the file watcher tried

  ManagerChannel& channel() { return channel_; }
  FrameTap* frames() { return frames_.get(); }
  CalibrationSession* calibration() { return calibration_.get(); }
  CameraPanel* camera() { return camera_.get(); }
  SimPanel* sim() { return sim_.get(); }
  GamePanel* game() { return game_.get(); }
  MovementStore* movements() { return movements_.get(); }
  MovementTrial* trial() { return trial_.get(); }
  BehaviorStore* behaviors() { return store_.get(); }

 private:
  ManagedEngine host_;
  ManagerOptions options_;
  ManagerChannel channel_;
  std::unique_ptr<BehaviorStore> store_;
  std::unique_ptr<FrameTap> frames_;
  std::unique_ptr<perception::CalibrationSwap> own_swap_;  // provided if the host has none
  std::unique_ptr<CalibrationSession> calibration_;
  std::unique_ptr<CameraPanel> camera_;
  std::unique_ptr<SimPanel> sim_;
  std::unique_ptr<GamePanel> game_;
  std::unique_ptr<Debugger> debugger_;
  std::unique_ptr<primitives::MotionLibrary> own_motions_;  // provided if the host has none
  std::unique_ptr<MovementStore> movements_;
  std::unique_ptr<MovementTrial> trial_;
  std::unique_ptr<JointPanel> joints_;
  bool held_ = false;  // the last may_step() held the loop at a breakpoint
  std::unique_ptr<ManagerServer> server_;
  void listen_to_behaviors();
  void serve_movements();
  void transition(const Component& machine, const std::string& from, const std::string& to);
  void diagnostic(const Diagnostic& d);

  std::uint64_t generation_ = 0;  // of the library, last told
  bool observing_ = false;        // the tap is the engine's PerceptionObserver
  BehaviorEvents own_events_;     // provided if the host has none
  BehaviorEvents* events_ = nullptr;
  BehaviorEvents previous_;       // the host's callbacks, called first and restored at the end
};

}  // namespace activa::manager
