// The Manager against a running engine: the forward player closed loop in the simulator through
// an engine host, from a copy of behaviors/, with its Manager on a free loopback port (0) and a
// known token. The
// test drives the cycles itself (cycle(), cycle_until()); a request that needs the loop to move
// while it waits (a camera frame, `activa push`) runs on another thread while the test cycles
// (while_cycling()). Nothing sleeps: waits are bounded polls of conditions.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <string>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_events.hpp"
#include "engine/language/behavior_library.hpp"
#include "engine/language/fsm_component.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/motion_library.hpp"
#include "tests/support/flat_camera.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/manager/manager_client.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/engine_host.hpp"
#include "tools/runner/game_session.hpp"

namespace activa::test {

inline constexpr const char* kToken = "test-token-0123456789abcdef";

struct ManagedSimOptions {
  std::uint64_t seed = 7;
  bool simulator = true;  // false: a host without simulator controls (as a replay would be)
  manager::ServerOptions server;
  double heartbeat_s = 5;  // breakpoints are released when no client was heard for this long
  bool game = false;  // a simulated GameController runs a half (with root "Game")
  const char* root = "Player";  // what the host starts (a still robot: "Inertial"); not a std::string: GCC 12 warns about such aggregates
};

struct ManagedSim {
  using Options = ManagedSimOptions;

  // In this order so that each goes after what uses it: the host stops its tree (whose
  // on_stop hooks still command the robot) before the simulator goes.
  TempDir dir;
  std::string behaviors;
  std::string motions;  // a copy of motions/, FixMove's and the Manager's movement files
  std::unique_ptr<primitives::MotionLibrary> library_of_motions;
  std::unique_ptr<platform::sim::Simulator> sim;
  BehaviorEvents events;
  std::unique_ptr<tools::GameSession> game;  // the robot's GameController link and the simulated one
  tools::EngineHost host{EngineOptions{100.0}};
  Engine& engine = host.engine();
  BehaviorLibrary* library = nullptr;
  manager::ManagerSession* session = nullptr;  // the host's
  std::vector<std::string> transitions;
  bool ok = false;

  ManagedSim() : ManagedSim(Options{}) {}
  explicit ManagedSim(Options o) {
    behaviors = dir.file("behaviors");
    std::filesystem::copy(ACTIVA_SOURCE_DIR "/behaviors", behaviors);
    motions = dir.file("motions");
    std::filesystem::copy(ACTIVA_SOURCE_DIR "/motions", motions);
    library_of_motions = std::make_unique<primitives::MotionLibrary>(motions);
    engine.provide(library_of_motions.get());
    const Diagnostics d = host.load_behaviors({behaviors});
    EXPECT_FALSE(has_errors(d)) << to_text(d);
    library = host.library();
    auto made = platform::sim::Simulator::from_scenario(flat_camera(platform::random_start(o.seed, 600)));
    EXPECT_TRUE(made.ok()) << made.message();
    if (!made.ok()) return;
    sim = std::move(*made.value);
    host.attach(sim->robot());
    events.on_transition = [this](const Component& c, const std::string& from, const std::string& to) {
      transitions.push_back(c.name() + ": " + from + " -> " + to);
    };
    engine.provide(&events);
    if (o.game) {
      gamecontroller::LinkConfig player;
      player.team_number = 5;
      player.player_number = 2;
      auto opened = tools::GameSession::open(tools::GameMode::Sim, player);
      EXPECT_TRUE(opened.ok()) << opened.message();
      if (!opened.ok()) return;
      game = std::move(*opened.value);
      game->attach(engine);
    }
    host.start(*engine.find(o.root), 0);
    manager::ManagerOptions m;
    m.listen.port = 0;  // any free port: tests never collide
    m.token = kToken;
    m.server = o.server;
    m.heartbeat_s = o.heartbeat_s;
    m.camera_settings_file = dir.file("camera_settings.yaml");  // where the camera settings' Save writes
    std::string error, note;
    session = host.serve_manager(m, o.simulator ? sim.get() : nullptr, o.simulator ? "sim" : "replay", error, note);
    ok = session != nullptr;
    EXPECT_TRUE(ok) << error;
  }

  manager::Target target(const std::string& token = kToken) const { return {"127.0.0.1", session->port(), token}; }
  manager::ManagerClient client(const std::string& token = kToken) const { return manager::ManagerClient(target(token)); }

  // One control-loop cycle, as a backend's loop runs it: the host's cycle (whose hook is the
  // Manager's boundary), then the simulator's step. False if the simulator is paused (nothing
  // advanced; the boundary still ran).
  bool cycle() {
    if (!session->may_step()) {
      session->boundary();
      return false;
    }
    if (game) game->before_cycle(*sim, nullptr);  // what the GameController says reaches this cycle
    host.cycle(seconds_to_nanos(sim->time()));
    sim->step(0.01);
    return true;
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) cycle();
  }
  // Cycles until `done()` (checked before each cycle), at most `max` cycles.
  template <class F>
  bool cycle_until(F&& done, int max = 3000) {
    for (int i = 0; i < max; ++i) {
      if (done()) return true;
      cycle();
    }
    return done();
  }
  // Runs `f` on another thread while this one keeps the loop going, for at most `max` cycles.
  template <class F>
  auto while_cycling(F&& f, int max = 20000) {
    auto fut = std::async(std::launch::async, std::forward<F>(f));
    for (int i = 0; i < max && fut.wait_for(std::chrono::seconds(0)) != std::future_status::ready; ++i) cycle();
    return fut.get();
  }

  nlohmann::json get(const std::string& path) const {
    const manager::Answer a = client().get(path);
    EXPECT_EQ(a.status, 200) << path << ": " << a.body << a.error;
    return a.json();
  }
  // A component in the published snapshot.
  nlohmann::json component(const std::string& name) const {
    const nlohmann::json snap = get("/api/v1/snapshot");  // named: a range-for over get(...)[...] would walk a destroyed temporary
    for (const auto& c : snap["components"])
      if (c["name"] == name) return c;
    ADD_FAILURE() << "no component " << name;
    return {};
  }
  static nlohmann::json input(const nlohmann::json& component, const std::string& name) {
    for (const auto& i : component["inputs"])
      if (i["name"] == name) return i;
    ADD_FAILURE() << "no input " << name;
    return {};
  }
  std::uint64_t last_command() const { return get("/api/v1/snapshot")["last_command"].get<std::uint64_t>(); }
  std::string state_of(const std::string& machine) const {
    const auto* c = dynamic_cast<const FsmComponent*>(engine.find(machine));
    return c ? c->state_name() : std::string();
  }
  std::string read_behavior(const std::string& name) const {
    std::ifstream in(behaviors + "/" + name, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
};

// 1-based line of the first occurrence of `what` in `text`, -1 if none.
inline int line_of(const std::string& text, const std::string& what) {
  const auto i = text.find(what);
  return i == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
}

}  // namespace activa::test
