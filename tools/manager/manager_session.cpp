#include "tools/manager/manager_session.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <utility>

#include "engine/core/engine.hpp"
#include "engine/language/behavior_library.hpp"
#include "platform/paths.hpp"
#include "platform/sim/simulator.hpp"
#include "primitives/calibration_swap.hpp"
#include "primitives/motion_library.hpp"
#include "tools/manager/calibration_session.hpp"
#include "tools/manager/camera_panel.hpp"
#include "tools/manager/behavior_store.hpp"
#include "tools/manager/debugger.hpp"
#include "tools/manager/frame_tap.hpp"
#include "tools/manager/game_panel.hpp"
#include "tools/manager/joint_panel.hpp"
#include "tools/manager/json_view.hpp"
#include "tools/manager/movement_store.hpp"
#include "tools/manager/movement_trial.hpp"
#include "tools/manager/sim_panel.hpp"

namespace activa::manager {

namespace {
// The fields of `activa check --format json` (valid UTF-8 whatever bytes a name holds), and the line.
nlohmann::json diagnostic_fields(const Diagnostic& d) {
  nlohmann::json j = nlohmann::json::parse(to_json({d})).at(0);
  j["text"] = d.str();
  return j;
}

// The folder a library reads as a whole: its first folder. Files given one by one have none.
std::string folder_of(const BehaviorLibrary& lib) {
  for (const auto& p : lib.paths()) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) return p;
  }
  return {};
}
}  // namespace

ManagerSession::ManagerSession(const ManagedEngine& host, ManagerOptions options)
    : host_(host), options_(std::move(options)) {}

ManagerSession::~ManagerSession() {
  if (server_) server_->stop();  // no thread reads the parts below once they go
  if (observing_) host_.engine.provide<perception::PerceptionObserver>(nullptr);
  if (events_ == &own_events_) host_.engine.provide<BehaviorEvents>(nullptr);
  if (own_motions_) host_.engine.provide<primitives::MotionLibrary>(nullptr);
  if (own_swap_) host_.engine.provide<perception::CalibrationSwap>(nullptr);
  if (joints_) joints_->restore();  // no joint left limp
  if (events_ && events_ != &own_events_) *events_ = previous_;
  // The Manager leaves nothing behind: its holds (whose on_stop hooks still have their robot
  // now), its overrides and its rates.
  Engine& e = host_.engine;
  while (!e.manager().held().empty()) e.manager_release(*e.manager().held().back().child);
  for (const auto& c : e.components()) {
    for (int i = 0; i < static_cast<int>(c->inputs().size()); ++i) e.release_input(*c, i);
    if (c->manager_rate_hz() > 0) e.set_manager_rate(*c, 0);
  }
}

// The host's BehaviorEvents, if it provides one, keeps telling the host first; the Manager hears
// the transitions and diagnostics after it.
void ManagerSession::listen_to_behaviors() {
  events_ = host_.engine.services().find<BehaviorEvents>();
  if (!events_) {
    events_ = &own_events_;
    host_.engine.provide(events_);
  }
  previous_ = *events_;
  events_->on_transition = [this](const Component& c, const std::string& from, const std::string& to) {
    if (previous_.on_transition) previous_.on_transition(c, from, to);
    transition(c, from, to);
  };
  events_->on_diagnostic = [this](const Diagnostic& d) {
    if (previous_.on_diagnostic)
      previous_.on_diagnostic(d);
    else if (events_ == &own_events_)
      std::fprintf(stderr, "%s\n", d.str().c_str());  // as the machines do when nobody listens
    diagnostic(d);
  };
}

// The movement files FixMove plays: the host's MotionLibrary if it has one, so that a save is
// what the next activation reads and a trial goes to the FixMove that plays. Joint limits are
// the simulated robot's, else the shipped Nao config's.
void ManagerSession::serve_movements() {
  auto* lib = host_.engine.services().find<primitives::MotionLibrary>();
  if (!lib) {
    own_motions_ = std::make_unique<primitives::MotionLibrary>();
    lib = own_motions_.get();
    host_.engine.provide(lib);
  }
  platform::RobotConfig robot;
  if (host_.simulator) {
    robot = host_.simulator->setup().robot;
  } else {
    auto cfg = platform::load_robot_config(platform::default_robot_config_path());
    if (!cfg.ok()) return;  // no limits to check against: no movement routes
    robot = *cfg.value;
  }
  std::vector<std::string> joints;
  for (const auto& [name, range] : robot.joints)
    if (host_.robot && host_.robot->has_joint(name)) joints.push_back(name);
  movements_ = std::make_unique<MovementStore>(lib->dir(), std::move(robot));
  if (!host_.robot) return;
  trial_ = std::make_unique<MovementTrial>(host_.engine, *lib, host_.robot, host_.simulator);
  joints_ = std::make_unique<JointPanel>(*host_.robot, host_.simulator ? &host_.simulator->robot() : nullptr, std::move(joints));
}

bool ManagerSession::start(std::string& error, std::string& note) {
  if (!options_.token_file.empty()) {
    auto t = read_token_file(options_.token_file);
    if (!t) {
      error = t.message();
      error.pop_back();  // the caller ends the line
      return false;
    }
    options_.token = *t;
  }
  if (host_.library) {
    BehaviorLibrary* lib = host_.library;
    generation_ = lib->generation();
    if (const std::string folder = folder_of(*lib); !folder.empty())
      store_ = std::make_unique<BehaviorStore>(
          folder, lib->native_catalogue(), [lib] { return lib->reload(); },
          [lib](const std::vector<SourceFile>& texts) { return lib->check_with(texts); });
  }
  if (host_.robot) {
    frames_ = std::make_unique<FrameTap>();
    // Perception hands its frames and overlay to the tap, unless the host watches them itself.
    if (!host_.engine.services().find<perception::PerceptionObserver>()) {
      host_.engine.provide(&frames_->observer());
      observing_ = true;
    }
    // Colour calibration: Apply reaches Perception through the host's swap, or the Manager's own.
    auto* swap = host_.engine.services().find<perception::CalibrationSwap>();
    if (!swap) {
      own_swap_ = std::make_unique<perception::CalibrationSwap>();
      swap = own_swap_.get();
      host_.engine.provide(swap);
    }
    calibration_ = std::make_unique<CalibrationSession>(options_.calibration_dir, swap);
    // Camera settings reach the robot between two cycles, as every other command.
    ManagerChannel* ch = &channel_;
    camera_ = std::make_unique<CameraPanel>(
        *host_.robot,
        [ch](std::function<void()> f) {
          ManagerCommand c;
          c.kind = ManagerCommand::Kind::Host;
          c.host = std::move(f);
          ch->post(std::move(c));
        },
        options_.camera_settings_file);
  }
  if (host_.simulator) sim_ = std::make_unique<SimPanel>(*host_.simulator, options_.speed);
  // The game, wherever the host gave the engine a GameController link (and, in a simulated game,
  // the simulated GameController with it).
  if (auto* link = host_.engine.services().find<gamecontroller::RobotLink>())
    game_ = std::make_unique<GamePanel>(*link, host_.engine.services().find<platform::sim::SimGame>(), host_.engine.clock());
  listen_to_behaviors();
  serve_movements();
  debugger_ = std::make_unique<Debugger>(static_cast<std::int64_t>(options_.heartbeat_s * 1e9));
  debugger_->publish();
  channel_.publish(host_.engine);  // readers never see "nothing yet" once the server answers

  ServerParts parts;
  parts.channel = &channel_;
  parts.behaviors = store_.get();
  parts.frames = frames_.get();
  parts.calibration = calibration_.get();
  parts.camera = camera_.get();
  parts.sim = sim_.get();
  parts.game = game_.get();
  parts.debugger = debugger_.get();
  parts.movements = movements_.get();
  parts.trial = trial_.get();
  parts.joints = joints_.get();
  parts.backend = host_.backend;
  if (BehaviorLibrary* lib = host_.library) parts.behaviors_generation = [lib] { return lib->generation(); };
  ServerOptions so = options_.server;
  so.listen = options_.listen;
  so.token = options_.token;
  server_ = std::make_unique<ManagerServer>(std::move(parts), so);
  if (!server_->start(error, note)) {
    server_.reset();
    return false;
  }
  return true;
}

std::string ManagerSession::url() const { return server_ ? server_->url() : std::string(); }
std::string ManagerSession::url_with_token() const { return server_ ? server_->url_with_token() : std::string(); }
const std::string& ManagerSession::token() const {
  static const std::string none;
  return server_ ? server_->token() : none;
}
int ManagerSession::port() const { return server_ ? server_->port() : 0; }

void ManagerSession::boundary() {
  channel_.apply(host_.engine);
  if (host_.library && host_.library->generation() != generation_) {
    generation_ = host_.library->generation();
    event("reload", {{"generation", generation_}});
  }
  if (frames_ && host_.robot) frames_->capture(*host_.robot);
  if (trial_) trial_->boundary();
  if (joints_) joints_->publish();
  const auto say = [this](const char* type, const nlohmann::json& fields) { event(type, fields); };
  if (sim_) sim_->publish(say);
  if (game_) game_->publish(say);
  debugger_->publish();  // before the state: a reader of the new state sees this one too
  channel_.publish(host_.engine);
}

bool ManagerSession::may_step() {
  if (debugger_->expire(steady_now_ns()))
    event("breakpoints_released", {{"reason", "no client heard from for the heartbeat time-out"}, {"timeout_s", options_.heartbeat_s}});
  switch (debugger_->gate()) {
    case Debugger::Gate::Hold:
      held_ = true;
      return false;
    case Debugger::Gate::Step:
      return true;  // one cycle, whatever the simulator's own pause
    case Debugger::Gate::Run:
      break;
  }
  if (std::exchange(held_, false) && sim_) sim_->restart_pacing();  // no catching up on the time held
  return !sim_ || sim_->may_step();
}

void ManagerSession::idle() {
  boundary();
  std::this_thread::sleep_for(std::chrono::milliseconds(10));  // paused: nothing to do until a command comes
}

void ManagerSession::pace() {
  if (sim_) sim_->pace();
}

void ManagerSession::transition(const Component& machine, const std::string& from, const std::string& to) {
  event("transition", {{"component", machine.name()}, {"from", from}, {"to", to}});
  if (debugger_ && debugger_->entered(machine.name(), to, host_.engine.cycles()))
    event("breakpoint", {{"component", machine.name()}, {"state", to}});
}

void ManagerSession::diagnostic(const Diagnostic& d) { event("diagnostic", diagnostic_fields(d)); }

void ManagerSession::event(const std::string& type, const nlohmann::json& fields) {
  channel_.event(type, json_text(fields), nanos_to_seconds(host_.engine.clock().now()));
}

void ManagerSession::reload_report(const Diagnostics& d) {
  for (const auto& x : d) channel_.post_event("diagnostic", json_text(diagnostic_fields(x)));
  if (has_errors(d)) channel_.post_event("reload_rejected", json_text(nlohmann::json{{"errors", to_text(d)}}));
}

}  // namespace activa::manager
