// A scenario: where the robot and ball start, what happens when (pushes, ball moves, robots
// appear), how long it runs and with which seed. YAML, e.g. platform/scenarios/default.yaml:
//
//   seed: 1
//   duration: 60
//   robot: {x: -1.0, y: 0.0, theta: 0.0, head_yaw: 0.0, head_pitch: 0.3}   # metres, radians
//   # or, instead of robot:, several playing robots (scenario_robots.hpp):
//   # robots: [{name: red-forward, team: red, x: -1, y: 0}, {name: blue-keeper, team: blue, role: keeper, x: 2.9}]
//   ball: {x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}
//   events:
//     - {t: 10.0, push: {direction: front}}           # falls on its front
//     - {t: 20.0, move_ball: {x: 1.0, y: 0.5, vx: 0.0, vy: 0.0}}
//     - {t: 0.0, add_robot: {x: 1.5, y: 0.3, theta: 3.14, team: blue}}
//   robot_config: ../config/nao_v32.yaml   # optional, relative to this file
//   field_config: ../config/field_spl2009.yaml
//   sim_config: ../config/sim_default.yaml
//   camera_settings: cameras.yaml           # optional: the cameras' settings at start (camera_settings_file.hpp)
//   camera_realism: {people: false, motion_blur: false}   # switches the camera effects (camera_realism.hpp)
//   game: {ready_s: 45, events: [{t: 30, penalise: {penalty: pushing}}]}  # see game_script.hpp
//
// Errors come back as "file:line:col: error: ..." and include unknown keys (typos).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/files/result.hpp"
#include "platform/sim/camera_realism.hpp"
#include "platform/sim/game_script.hpp"
#include "platform/sim/scenario_robots.hpp"
#include "platform/sim/world.hpp"

namespace activa::platform {

struct ScenarioEvent {
  enum class Kind : std::uint8_t { Push, MoveBall, AddRobot };
  double t = 0.0;
  Kind kind = Kind::Push;
  bool fall_front = true;                             // push: falls on its front (else back)
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();     // add_robot: x, y, theta; move_ball: x, y
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // move_ball
  sim::Team team = sim::Team::Blue;                   // add_robot
  int line = 0;                                       // where it was written, for messages
};

struct Scenario {
  std::string file;
  std::uint64_t seed = 1;
  double duration = 60.0;
  Eigen::Vector3d robot_pose = Eigen::Vector3d(-1.0, 0.0, 0.0);
  double head_yaw = 0.0;
  double head_pitch = 0.0;
  std::vector<ScenarioRobot> robots;  // several playing robots; empty: the one `robot:`
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d ball_velocity = Eigen::Vector2d::Zero();
  std::vector<ScenarioEvent> events;  // sorted by time (stable: same-time events keep file order)
  std::string robot_config, field_config, sim_config;  // absolute or resolved paths
  std::string camera_settings;  // resolved path; empty: the default (neutral) settings
  RealismSwitches camera_realism;  // overrides the sim config's effects (camera_realism.hpp)
  std::optional<GameScript> game;  // a game against the simulated GameController
};

Result<Scenario> parse_scenario(const std::string& text, const std::string& file);
Result<Scenario> load_scenario(const std::string& path);
// A random kick-off for the forward: robot anywhere in its own half (x < 0) facing anywhere,
// ball anywhere on the field; default configs; deterministic for a seed.
Scenario random_start(std::uint64_t seed, double duration = 120.0);

}  // namespace activa::platform
