// A match run: the scenario's `robots:` list playing in one simulated world, each robot with its
// own engine host (behaviour folders, root component, seed stream, cameras), its own event log
// OUT/robot-<name>/run.jsonl, statistics and Manager; the world's log (events of every robot,
// tagged with its name, and the ball) is OUT/run.jsonl. Every cycle each robot's engine runs
// once, in the list's order, then the world advances one cycle. Goals are counted per team: red
// attacks +x, blue -x (platform/sim/scenario_robots.hpp); an own goal is reported for the robot
// that touched the ball last. Used by `activa sim --scenario` with `robots:` and the benchmark.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "platform/sim/run_scenario.hpp"
#include "platform/sim/scenario.hpp"
#include "tools/manager/manager_session.hpp"
#include "tools/runner/sim_run.hpp"

namespace activa::tools {

struct MatchRunOptions {
  std::string out;      // OUT/run.jsonl and OUT/robot-<name>/run.jsonl; empty: no logs
  std::string motions;  // FixMove's movement files; default: the repository's motions/
  platform::sim::RunOptions run;  // pacing, pictures, progress (log_path is set from `out`)
  platform::sim::RefereeRules referee{true, true};
  bool watch = false;  // reload each robot's edited behaviour files
  bool team_messages = true;  // each robot's Team component talks to its teammates (team_network.hpp)
  // The Manager of each robot: this address, the port plus the robot's index (0 stays "any free
  // one"), unless the robot's `manager:` says otherwise; none when unset or off.
  std::optional<manager::ManagerOptions> manager;
  std::function<void(const std::string& robot, const manager::ManagerSession&, const std::string& note)> on_manager;
};

struct MatchGoal {
  double t = 0;
  platform::sim::Team for_team = platform::sim::Team::Red;  // the team it counts for
  std::string by;  // the robot that touched the ball last ("" if none did)
  bool own = false;  // `by` put it into the goal its own team defends
};

struct MatchRobotResult {
  std::string name;
  platform::sim::Team team = platform::sim::Team::Red;
  std::string role, root;
  SimRunResult run;  // goals: the team's, own ones marked (by this robot or a team mate)
  int own_goals_by_me = 0;
  std::string team_messages;  // the summary's line: sent, read, dropped (team_network.hpp)
};

struct MatchRunResult {
  Diagnostics diagnostics;
  bool ran = false;
  double sim_time = 0;
  std::vector<MatchRobotResult> robots;
  std::vector<MatchGoal> goals;
  int score(platform::sim::Team t) const;
};

MatchRunResult run_match(const platform::Scenario& scenario, const MatchRunOptions& options);

// Who a goal counts for and whose own goal it is, from the goal's side and the last toucher.
MatchGoal attribute_goal(const platform::sim::GoalEvent& g, const std::vector<std::string>& names,
                         const std::vector<platform::sim::Team>& teams);

// A robot's behaviours learn the goal they attack: Player's `goal` param (the net to score in) is
// set to its colour and Keeper's `own_goal` (the one it defends) to the other's, as a parent's
// modulation would be (a reload keeps them). Nothing for a component a robot does not have.
void tell_attacked_goal(Engine& engine, const platform::FieldConfig& field, platform::sim::Team team);

std::string format_match_summary(const MatchRunResult& r);

}  // namespace activa::tools
