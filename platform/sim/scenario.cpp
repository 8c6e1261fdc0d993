#include "platform/sim/scenario.hpp"

#include <cmath>

#include <algorithm>
#include <filesystem>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/paths.hpp"

namespace activa::platform {
namespace {

std::string resolve(const std::string& file, const std::string& rel) {
  namespace fs = std::filesystem;
  const fs::path p(rel);
  if (p.is_absolute()) return rel;
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace

Result<Scenario> parse_scenario(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "a scenario must be a map (seed, duration, robot, ball, events)");
  if (!root) return r.result(Scenario{});
  Scenario s;
  s.file = file;
  r.check_keys(root, {"seed", "duration", "robot", "ball", "events", "robot_config", "field_config", "sim_config",
                      "camera_settings", "game", "robots", "camera_realism"});
  if (const YAML::Node seed = root["seed"]) {
    std::int64_t v = 0;
    const NumberProblem p = is_plain(seed) ? read_integer(seed.Scalar(), v) : NumberProblem::NotANumber;
    if (p != NumberProblem::None || v < 0)
      r.error(seed, "seed must be a non-negative integer" + number_hint(p));
    else
      s.seed = static_cast<std::uint64_t>(v);
  }
  s.duration = r.number(root, "duration", s.duration);
  if (s.duration <= 0) r.error(root["duration"], "duration must be positive");
  if (root["robot"]) {
    const YAML::Node rb = r.map(root, "robot");
    r.check_keys(rb, {"x", "y", "theta", "head_yaw", "head_pitch"}, "robot");
    s.robot_pose = Eigen::Vector3d(r.number(rb, "x", s.robot_pose.x()), r.number(rb, "y", s.robot_pose.y()),
                                   r.number(rb, "theta", s.robot_pose.z()));
    s.head_yaw = r.number(rb, "head_yaw", 0.0);
    s.head_pitch = r.number(rb, "head_pitch", 0.0);
  }
  if (const YAML::Node rs = root["robots"]) {
    if (root["robot"])
      r.error(rs, "robots replaces robot: place the first robot in the list");
    else
      read_scenario_robots(r, rs, file, s.robots);
  }
  if (root["ball"]) {
    const YAML::Node b = r.map(root, "ball");
    r.check_keys(b, {"x", "y", "vx", "vy"}, "ball");
    s.ball = Eigen::Vector2d(r.number(b, "x", 0.0), r.number(b, "y", 0.0));
    s.ball_velocity = Eigen::Vector2d(r.number(b, "vx", 0.0), r.number(b, "vy", 0.0));
  }
  const YAML::Node ev = root["events"];
  if (ev && !ev.IsSequence() && !ev.IsNull()) r.error(ev, "events must be a list");
  if (ev && ev.IsSequence()) {
    for (const YAML::Node& e : ev) {
      if (!e.IsMap()) {
        r.error(e, "an event must be a map like {t: 1.0, push: {direction: front}}");
        continue;
      }
      r.check_keys(e, {"t", "push", "move_ball", "add_robot"}, "an event");
      ScenarioEvent x;
      x.line = r.mark(e).line;
      x.t = r.number(e, "t");
      if (x.t < 0) r.error(e["t"], "event time must not be negative");
      const int kinds = (e["push"] ? 1 : 0) + (e["move_ball"] ? 1 : 0) + (e["add_robot"] ? 1 : 0);
      if (kinds != 1) {
        r.error(e, "an event needs exactly one of push, move_ball, add_robot");
        continue;
      }
      if (e["push"]) {
        const YAML::Node p = r.map(e, "push");
        r.check_keys(p, {"direction"}, "push");
        x.kind = ScenarioEvent::Kind::Push;
        const std::string d = r.string(p, "direction");
        if (d != "front" && d != "back") r.error(p["direction"] ? p["direction"] : p, "direction must be front or back, found '" + d + "'");
        x.fall_front = d == "front";
      } else if (e["move_ball"]) {
        const YAML::Node m = r.map(e, "move_ball");
        r.check_keys(m, {"x", "y", "vx", "vy"}, "move_ball");
        x.kind = ScenarioEvent::Kind::MoveBall;
        x.pose = Eigen::Vector3d(r.number(m, "x"), r.number(m, "y"), 0.0);
        x.velocity = Eigen::Vector2d(r.number(m, "vx", 0.0), r.number(m, "vy", 0.0));
      } else {
        const YAML::Node a = r.map(e, "add_robot");
        r.check_keys(a, {"x", "y", "theta", "team"}, "add_robot");
        x.kind = ScenarioEvent::Kind::AddRobot;
        x.pose = Eigen::Vector3d(r.number(a, "x"), r.number(a, "y"), r.number(a, "theta", 0.0));
        const std::string team = r.string(a, "team", "blue");
        if (team != "red" && team != "blue") r.error(a["team"], "team must be red or blue, found '" + team + "'");
        x.team = team == "red" ? sim::Team::Red : sim::Team::Blue;
      }
      s.events.push_back(x);
    }
  }
  std::stable_sort(s.events.begin(), s.events.end(), [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
  if (root["camera_realism"]) s.camera_realism = read_realism_switches(r, root["camera_realism"]);
  if (root["game"]) s.game = read_game_script(r, root["game"]);
  s.robot_config = root["robot_config"] ? resolve(file, r.string(root, "robot_config")) : default_robot_config_path();
  s.field_config = root["field_config"] ? resolve(file, r.string(root, "field_config")) : default_field_config_path();
  s.sim_config = root["sim_config"] ? resolve(file, r.string(root, "sim_config")) : default_sim_params_path();
  if (root["camera_settings"]) s.camera_settings = resolve(file, r.string(root, "camera_settings"));
  return r.result(std::move(s));
}

Result<Scenario> load_scenario(const std::string& path) {
  return load_user_file(path, parse_scenario, "cannot open scenario file");
}

Scenario random_start(std::uint64_t seed, double duration) {
  Scenario s;
  s.file = "random start, seed " + std::to_string(seed);
  s.seed = seed;
  s.duration = duration;
  s.robot_config = default_robot_config_path();
  s.field_config = default_field_config_path();
  s.sim_config = default_sim_params_path();
  // Our own generator arithmetic, so every platform draws the same starts for a seed.
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull;
  auto uniform = [&](double lo, double hi) {
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    const double u = static_cast<double>((x * 0x2545F4914F6CDD1Dull) >> 11) / 9007199254740992.0;
    return lo + (hi - lo) * u;
  };
  // Inside the lines, a little away from them so the ball is in play. Drawn one by one, last
  // coordinate first: the order in which a call's arguments are evaluated is unspecified (GCC
  // went right to left, clang left to right, so clang's builds played other starts for a seed);
  // this is the order GCC drew, which the measured results are of.
  const double theta = uniform(-M_PI, M_PI), robot_y = uniform(-1.8, 1.8), robot_x = uniform(-2.8, -0.2);
  s.robot_pose = Eigen::Vector3d(robot_x, robot_y, theta);
  s.head_yaw = 0;
  s.head_pitch = 0.3;
  for (;;) {  // not under the robot
    const double ball_y = uniform(-1.8, 1.8), ball_x = uniform(-2.7, 2.7);
    s.ball = Eigen::Vector2d(ball_x, ball_y);
    if ((s.ball - s.robot_pose.head<2>()).norm() > 0.3) break;
  }
  return s;
}

}  // namespace activa::platform
