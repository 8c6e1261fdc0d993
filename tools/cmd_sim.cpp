// `activa sim`: the forward player closed loop in the embedded simulator.
#include <filesystem>
#include <iostream>
#include <random>

#include "platform/gamecontroller/player_config.hpp"
#include "tools/command.hpp"
#include "tools/manager/access.hpp"
#include "tools/runner/game_session.hpp"
#include "tools/runner/match_run.hpp"
#include "tools/runner/sim_run.hpp"
#include "tools/runner/summary.hpp"

namespace activa::tools {
namespace {

struct SimArgs {
  std::string scenario;
  long long seed = -1;
  double duration = 120;
  std::string out = "out";
  std::vector<std::string> behaviors;
  std::string motions;
  std::string root = "Game";
  bool game = false;              // the simulated GameController runs a half
  std::string gamecontroller;     // "sim" (as --game) or "listen" (a real one on the network)
  std::string player_config;
  double half = 600;
  bool realtime = false;
  bool no_watch = false;
  bool until_goal = false;
  double frames_every = 0;
  std::string manager = "127.0.0.1:7070";
  std::string manager_token_file;
  std::string camera_settings;  // the cameras' settings at start (the scenario's camera_settings: otherwise)
  double speed = -1;  // -1: real time with the Manager, as fast as it goes without
};

// A scenario's `robots:`: every robot with its own engine, log folder and Manager (the
// --manager port plus the robot's index, unless its entry says otherwise).
int run_robots(const SimArgs& a, const platform::Scenario& sc, const manager::ListenAddress& manager_at) {
  if (sc.game) {
    std::cerr << sc.file << ": error: a game: section with several robots is not supported yet\n";
    return 1;
  }
  MatchRunOptions o;
  o.out = a.out;
  o.motions = a.motions;
  o.watch = !a.no_watch;
  o.run.summary_png = a.out + "/replay.png";
  o.run.replay_dir = a.out + "/replay";
  o.run.replay_every = 2.0;
  o.run.progress = &std::cout;
  o.run.realtime = a.realtime || (manager_at.off && a.speed > 0);
  if (!manager_at.off) {
    manager::ManagerOptions m;
    m.listen = manager_at;
    m.token_file = a.manager_token_file;
    m.calibration_dir = a.out + "/calibration";
    m.camera_settings_file = !sc.camera_settings.empty() ? sc.camera_settings : a.out + "/camera_settings.yaml";
    m.speed = a.speed >= 0 ? a.speed : 1.0;
    o.manager = m;
    o.on_manager = [](const std::string& robot, const manager::ManagerSession& s, const std::string& note) {
      if (!note.empty()) std::cout << note << "\n";
      std::cout << "manager of " << robot << ": " << s.url_with_token() << "\n" << std::flush;
    };
  }
  std::filesystem::create_directories(a.out);
  for (const auto& r : sc.robots)
    std::cout << "robot " << r.name << " (" << (r.team == platform::sim::Team::Red ? "red" : "blue") << " " << r.role
              << ", root " << r.root << ") at (" << r.pose.x() << ", " << r.pose.y() << ", " << r.pose.z() << " rad)\n";
  const MatchRunResult r = run_match(sc, o);
  if (!r.ran) {
    std::cerr << to_text(r.diagnostics);
    return 1;
  }
  std::cout << format_match_summary(r) << "event logs: " << a.out << "/run.jsonl (the world) and " << a.out
            << "/robot-<name>/run.jsonl\n";
  return 0;
}

int run(const SimArgs& a) {
  std::string error;
  const auto manager_at = manager::parse_listen_address(a.manager, error);
  if (!manager_at) {
    std::cerr << error << "\n";
    return 2;
  }
  platform::Scenario sc;
  if (!a.scenario.empty()) {
    auto loaded = platform::load_scenario(a.scenario);
    if (!loaded.ok()) {
      std::cerr << loaded.message();
      return 1;
    }
    sc = *loaded.value;
    if (a.seed >= 0) sc.seed = static_cast<std::uint64_t>(a.seed);
  } else {
    const std::uint64_t seed = a.seed >= 0 ? static_cast<std::uint64_t>(a.seed) : std::random_device{}() % 100000;
    sc = platform::random_start(seed, a.duration);
    std::cout << "random start, seed " << seed << " (rerun with --seed " << seed << ")\n";
  }
  if (!a.camera_settings.empty()) sc.camera_settings = std::filesystem::absolute(a.camera_settings).string();
  if (!sc.robots.empty()) return run_robots(a, sc, *manager_at);
  // The game: the scenario's own (a `game:` section), or the league's defaults with --game.
  const bool listen = a.gamecontroller == "listen";
  const bool simulated = !listen && (a.game || a.gamecontroller == "sim" || sc.game);
  std::unique_ptr<GameSession> session;
  if (simulated || listen) {
    auto player = gamecontroller::load_player_config(a.player_config.empty() ? gamecontroller::default_player_config_path()
                                                                             : a.player_config);
    if (!player) {
      std::cerr << player.message();
      return 1;
    }
    platform::GameScript script = sc.game.value_or(platform::GameScript{});
    if (!sc.game) script.half_s = a.half;
    auto opened = GameSession::open(listen ? GameMode::Listen : GameMode::Sim, *player.value, script);
    if (!opened) {
      std::cerr << opened.message();
      return 1;
    }
    session = std::move(*opened.value);
    // A random start plays the whole half; the run stops 2 s after FINISHED. Every goal adds a
    // READY and a SET to the half's playing time, and this robot scores about every 30 s of
    // playing, so the bound allows a goal every 10 s (8 goals, the old bound, ended a 600 s half
    // in READY).
    if (simulated && a.scenario.empty())
      sc.duration = script.initial_s + script.half_s + (script.half_s / 10 + 1) * (script.ready_s + script.set_s + 1);
    std::cout << "player " << int(player.value->player_number) << " of team " << int(player.value->team_number)
              << (listen ? ", following the GameController on " + session->link().config().listen.str()
                         : std::string(", the simulated GameController runs the game"))
              << "\n";
  }
  std::filesystem::create_directories(a.out);
  SimRunOptions o;
  o.game = session.get();
  if (simulated)  // the run ends shortly after the half
    o.run.stop = [&session](const platform::sim::Simulator& s) {
      const double end = session->game()->finished_at();
      return end >= 0 && s.time() > end + 2;
    };
  if (listen) o.run.realtime = true;  // a real GameController keeps the wall clock
  o.behaviors = a.behaviors;
  o.motions = a.motions;
  o.root = a.root;
  o.watch = !a.no_watch;
  o.stop_at_first_goal = a.until_goal;
  o.run.log_path = a.out + "/run.jsonl";
  o.run.summary_png = a.out + "/replay.png";
  o.run.replay_dir = a.out + "/replay";
  o.run.replay_every = 2.0;
  if (a.frames_every > 0) {
    o.run.frames_dir = a.out + "/camera";
    o.run.frames_every = a.frames_every;
  }
  o.run.realtime = o.run.realtime || a.realtime;
  o.run.progress = &std::cout;
  if (!manager_at->off) {
    // A person drives the Manager: real time unless told otherwise, paced by the Manager so
    // that its speed control and pause work.
    manager::ManagerOptions m;
    m.listen = *manager_at;
    m.token_file = a.manager_token_file;
    m.calibration_dir = a.out + "/calibration";  // the Manager's colour calibrations
    // The Manager's Save writes the settings back where they were read from, else beside the run.
    m.camera_settings_file = !sc.camera_settings.empty() ? sc.camera_settings : a.out + "/camera_settings.yaml";
    m.speed = listen ? 1.0 : a.speed >= 0 ? a.speed : 1.0;  // a real GameController keeps the wall clock
    o.run.realtime = false;
    o.manager = m;
    o.on_manager = [](const manager::ManagerSession& s, const std::string& note) {
      if (!note.empty()) std::cout << note << "\n";
      std::cout << "manager: " << s.url_with_token() << "\n"
                << "  curl -H 'Authorization: Bearer " << s.token() << "' " << s.url() << "api/v1/components\n"
                << std::flush;  // at once, also into a pipe or a file
    };
  } else if (a.speed > 0) {
    o.run.realtime = true;
  }
  std::cout << "robot at (" << sc.robot_pose.x() << ", " << sc.robot_pose.y() << ", " << sc.robot_pose.z()
            << " rad), ball at (" << sc.ball.x() << ", " << sc.ball.y() << "), " << sc.duration << " s\n";
  const SimRunResult r = run_sim(sc, o);
  if (!r.ran) {
    std::cerr << to_text(r.diagnostics);
    return 1;
  }
  std::cout << format_summary(r);
  if (session) std::cout << session->summary();
  std::cout << "event log: " << o.run.log_path << "\ntop-down replay: " << o.run.summary_png << " and "
            << o.run.replay_dir << "/replay_*.png\n";
  return 0;
}

const CommandRegistrar reg([](CLI::App& app) {
  auto* sub = app.add_subcommand("sim", "Play the forward player closed loop in the embedded simulator (under the Game rules; --root Player without them)");
  auto a = std::make_shared<SimArgs>();
  sub->add_option("--scenario", a->scenario, "scenario YAML (default: a random start)");
  sub->add_option("--seed", a->seed, "seed of the random start (or override the scenario's)");
  sub->add_option("--duration", a->duration, "simulated seconds of a random start")->capture_default_str();
  sub->add_option("--out", a->out, "folder for run.jsonl, replay.png and replay/")->capture_default_str();
  sub->add_option("--behaviors", a->behaviors, "behaviour folders or files (default: behaviors/)");
  sub->add_option("--motions", a->motions, "folder of FixMove's movement files (default: motions/)");
  sub->add_option("--root", a->root, "component the root activates")->capture_default_str();
  sub->add_option("--frames-every", a->frames_every, "save a camera frame PNG every N simulated seconds");
  sub->add_flag("--game", a->game, "play a half against the simulated GameController (initial, ready, set, playing)");
  sub->add_option("--gamecontroller", a->gamecontroller,
                  "sim: as --game; listen: follow a real GameController on the network (UDP 3838, paced in real time)")
      ->check(CLI::IsMember({"sim", "listen"}));
  sub->add_option("--player-config", a->player_config, "player and team number, GameController address and ports (default: platform/config/player.yaml)");
  sub->add_option("--half", a->half, "seconds of the half with --game (the scenario's game: section wins)")->capture_default_str();
  sub->add_flag("--realtime", a->realtime, "pace at wall-clock speed");
  sub->add_flag("--no-watch", a->no_watch, "do not hot-reload edited behaviour files");
  sub->add_flag("--until-goal", a->until_goal, "stop at the first goal");
  sub->add_option("--manager", a->manager, "the Manager's address ADDR:PORT (port 0: any free one), or off")
      ->capture_default_str();
  sub->add_option("--manager-token-file", a->manager_token_file, "read the Manager's token from this file (default: a random one)");
  sub->add_option("--camera-settings", a->camera_settings,
                  "camera settings YAML loaded at start (brightness, exposure, ...; default: the scenario's, else neutral)");
  sub->add_option("--speed", a->speed, "times real time (0: as fast as it goes); default 1 with the Manager, 0 without");
  sub->callback([a] { exit_code() = run(*a); });
});

}  // namespace
}  // namespace activa::tools
