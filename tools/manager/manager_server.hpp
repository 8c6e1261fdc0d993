// The Manager's server (paper section 6): an HTTP/1.1 JSON API under /api/v1 with a Server-Sent
// Events stream, in every process that runs an engine (docs/manager-api.md). Its threads never
// touch the engine: they read what the loop published and post commands to the channel.
// Every request needs the run's token; bodies are capped, file names confined, requests from
// other sites' pages refused, and slow or idle connections time out on a bounded thread pool.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "tools/manager/access.hpp"

namespace activa {
class ManagerChannel;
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

// What the server serves; everything but the channel is optional (its endpoints answer 404).
struct ServerParts {
  ManagerChannel* channel = nullptr;
  BehaviorStore* behaviors = nullptr;
  FrameTap* frames = nullptr;
  CalibrationSession* calibration = nullptr;  // colour calibration (with cameras)
  CameraPanel* camera = nullptr;  // camera settings (with cameras)
  SimPanel* sim = nullptr;  // sim backend only
  GamePanel* game = nullptr;  // only where the engine has a GameController link
  Debugger* debugger = nullptr;  // breakpoints, pause and step (docs/manager-api.md)
  MovementStore* movements = nullptr;  // the fixed-movement tool's files
  MovementTrial* trial = nullptr;      // trying a movement through FixMove
  JointPanel* joints = nullptr;        // joint angles and stiffness
  std::function<std::uint64_t()> behaviors_generation;  // any thread: reloads applied so far
  std::string backend = "sim";
};

struct ServerOptions {
  ListenAddress listen;
  std::string token;
  int max_streams = 64;      // live streams at once; each holds a thread
  int workers = 16;          // threads for everything else
  int read_timeout_ms = 5000;   // a request that does not arrive in this time is dropped
  int write_timeout_ms = 5000;  // a client that does not read in this time is dropped
  int keep_alive_s = 5;         // an idle kept-alive connection is closed after this
  std::size_t max_body = 1 << 20;
  int frame_wait_ms = 1000;  // how long a camera request waits for a fresh frame
  // The built web pages: unset, the build folder's web/ (default_web_root()); empty: none.
  // (An optional, not a call in the initializer: GCC 12 warns about such aggregates.)
  std::optional<std::string> web_root;
  static std::string default_web_root();
};

class ManagerServer {
 public:
  ManagerServer(ServerParts parts, ServerOptions options);
  ~ManagerServer();
  ManagerServer(const ManagerServer&) = delete;
  ManagerServer& operator=(const ManagerServer&) = delete;

  // Binds and serves on its own threads. A port in use is said in `note` and a free one is
  // taken. False with `error` if it cannot listen at all.
  bool start(std::string& error, std::string& note);
  void stop();

  int port() const;
  std::string url() const;             // http://HOST:PORT/
  std::string url_with_token() const;  // what a person pastes: http://HOST:PORT/?token=T
  const std::string& token() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace activa::manager
