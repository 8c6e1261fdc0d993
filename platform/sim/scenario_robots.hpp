// The `robots:` list of a scenario: several playing robots in one world, each placed by team and
// role, with its own behaviours, root component and Manager port. Read by parse_scenario through
// the same YAML layer (errors are file:line:col, unknown keys refused).
//
//   robots:
//     - {name: red-forward, team: red, role: forward, x: -1, y: 0, theta: 0}
//     - {name: blue-keeper, team: blue, role: keeper, x: 4.5, y: 0, theta: 3.14,
//        behaviors: [../../behaviors], root: Keeper, manager: off}
//
// Keys of an entry: name (required; letters, digits, '-' and '_', unique: it names the robot's log
// folder robot-<name>/), team (red or blue, required), role (forward or keeper; default forward),
// x, y, theta (world frame, metres and radians), head_yaw, head_pitch, behaviors (folders or files,
// relative to the scenario; default: the repository's behaviors/), root (default: Game for a
// forward, Keeper for a keeper), manager (ADDR:PORT, or off; default: the run's Manager address
// with its port plus the robot's index).
//
// Which goal a team attacks (README "Several robots"): red attacks +x (the field config's plus_x
// goal, sky blue on the SPL 2009 field), blue attacks -x. Each robot sees the field in its own
// frame, +x towards the goal it attacks (its Perception is told which goal that is), and its
// behaviours' `Player.goal` param is set to that goal's colour.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "platform/sim/world.hpp"

namespace YAML {
class Node;
}

namespace activa {
class YamlReader;
}

namespace activa::platform {

struct ScenarioRobot {
  std::string name;
  sim::Team team = sim::Team::Red;
  std::string role = "forward";
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  // world frame
  double head_yaw = 0.0;
  double head_pitch = 0.0;
  std::vector<std::string> behaviors;  // resolved paths; empty: the default folder
  std::string root;                    // never empty after parsing
  std::string manager;                 // empty: base port + index; "off"; or ADDR:PORT
  int line = 0;
};

// Reads a `robots:` node into `out`; paths are resolved against `file`'s folder.
void read_scenario_robots(YamlReader& r, const YAML::Node& list, const std::string& file,
                          std::vector<ScenarioRobot>& out);

// The goal colour a team attacks is the plus_x one for red, the minus_x one for blue.
inline int attacked_side(sim::Team t) { return t == sim::Team::Red ? 1 : -1; }

}  // namespace activa::platform
