// Runs a behaviour tree (the forward Player by default) closed loop in the embedded simulator:
// the engine steps on simulated time, Perception sees only rendered camera frames, the event
// log gets transitions, activations and the simulator's events, and the behaviour folder is
// hot-reloaded while it plays. Used by `activa sim`, the acceptance tests and the benchmark.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/files/diagnostic.hpp"
#include "engine/core/introspection.hpp"
#include "platform/sim/scenario.hpp"
#include "platform/sim/run_scenario.hpp"

namespace activa {
class Engine;
class BehaviorLibrary;
}

namespace activa::tools {

struct PlayerRunOptions {
  std::vector<std::string> behaviors;  // folders or files; default: the repository's behaviors/
  std::string root = "Player";
  platform::sim::RunOptions run;
  bool stop_at_first_goal = false;
  bool kickoff_after_goal = true;  // the referee puts the ball back on the centre spot
  // The referee puts a ball that went out back in once it has stopped: 0.3 m inside the line it
  // crossed and 1 m towards the kicking team's own goal (a simplified SPL 2009 throw-in).
  bool throw_in = true;
  bool watch = false;              // reload edited behaviour files while running (inotify thread)
  // Called after every cycle (tests edit files and reload here).
  std::function<void(Engine&, BehaviorLibrary&, double t)> on_cycle;
};

struct GoalRecord {
  double t;
  bool own;  // into the goal we defend
};

struct PlayerRunResult {
  Diagnostics diagnostics;  // load errors (then nothing ran) and run-time reports
  bool ran = false;
  double sim_time = 0;
  std::vector<GoalRecord> goals;
  int falls = 0;
  int camera_switches = 0;
  int throw_ins = 0;
  std::uint64_t cycles = 0, hook_calls = 0;
  std::vector<double> cost_per_frame_us;  // engine CPU per 30 Hz camera cycle
  std::vector<std::string> transitions;   // "Player: LookForBall -> Approach @ 1.2"
  std::string tree_at_end;                // the activation tree and statistics, as text
  struct ComponentStats {
    std::string name;
    StepStats stats;
  };
  std::vector<ComponentStats> component_stats;
  std::vector<std::string> written;

  int scored() const;
  int own_goals() const;
  double first_goal_time() const;  // -1 if none
};

PlayerRunResult run_player(const platform::Scenario& scenario, const PlayerRunOptions& options);

// Default behaviour folder (absolute, so the binary works from any directory).
std::string default_behaviors_dir();

// The printed summary of a run: goals and their times, falls, camera switches, CPU statistics.
std::string format_summary(const PlayerRunResult& r);

}  // namespace activa::tools
