// A sim run: a behaviour tree (the Game by default: the Player under the league's rules) played closed loop in the embedded
// simulator through an engine host. The engine steps on simulated time, Perception sees only
// rendered camera frames, the event log gets transitions, activations and the simulator's
// events, the referee puts the ball back in play, and the behaviour folder is hot-reloaded
// while it plays. Used by `activa sim`, `activa score`, the player tests and the benchmark.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "platform/sim/referee.hpp"
#include "platform/sim/run_scenario.hpp"
#include "platform/sim/scenario.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/pose_check.hpp"
#include "tools/runner/run_statistics.hpp"

namespace activa {
class Engine;
class BehaviorLibrary;
}

namespace activa::tools {

class GameSession;

struct SimRunOptions {
  std::vector<std::string> behaviors;  // folders or files; default: the repository's behaviors/
  std::string motions;                 // FixMove's movement files; default: the repository's motions/
  std::string root = "Game";           // the Player under the rules; without a GameController it plays
  platform::sim::RunOptions run;       // log, pictures, pacing (its referee is set from below)
  bool stop_at_first_goal = false;     // also leaves the ball in the net (no kick-off)
  platform::sim::RefereeRules referee{true, true};
  bool watch = false;                  // reload edited behaviour files while running (inotify thread)
  // A game: the robot's GameController link and perhaps the simulated GameController, which then
  // decides what the referee does to the ball (kick-offs in SET, throw-ins while playing). Not owned.
  GameSession* game = nullptr;
  // Called after every cycle, at the cycle boundary (tests edit files and reload here).
  std::function<void(Engine&, BehaviorLibrary&, double t)> on_cycle;
  // The Manager (docs/manager-api.md); none unless given. on_manager is told once it listens
  // (its URL, and a note such as a port in use that was replaced).
  std::optional<manager::ManagerOptions> manager;
  std::function<void(const manager::ManagerSession&, const std::string& note)> on_manager;
};

struct GoalRecord {
  double t;
  bool own;  // into the goal we defend
};

struct SimRunResult {
  Diagnostics diagnostics;  // load errors (then nothing ran) and run-time reports
  bool ran = false;
  double sim_time = 0;
  std::vector<GoalRecord> goals;
  int falls = 0;
  int camera_switches = 0;
  int throw_ins = 0;
  std::uint64_t cycles = 0, hook_calls = 0;
  std::vector<double> cost_per_frame_us;  // engine CPU per 30 Hz camera cycle
  PoseErrors pose_errors;                 // of each goal-based pose estimate against the truth
  std::vector<std::string> transitions;   // "Player: LookForBall -> Approach @ 1.2"
  std::string tree_at_end;                // the activation tree and statistics, as text
  std::vector<ComponentStats> component_stats;
  std::vector<std::string> written;

  int scored() const;
  int own_goals() const;
  double first_goal_time() const;  // -1 if none
};

SimRunResult run_sim(const platform::Scenario& scenario, const SimRunOptions& options);

// Default behaviour folder (absolute, so the binary works from any directory).
std::string default_behaviors_dir();

}  // namespace activa::tools
