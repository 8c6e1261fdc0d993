#include "platform/sim/sim_params.hpp"

#include <algorithm>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/paths.hpp"

namespace activa::platform {

Result<SimParams> parse_sim_params(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "sim config must be a map");
  if (!root) return r.result(SimParams{});
  SimParams c;
  r.check_keys(root, {"physics_dt", "pose_sample_period", "image", "colours", "camera_realism"});
  c.physics_dt = r.number(root, "physics_dt");
  if (r.has_number(root, "physics_dt") && (c.physics_dt <= 0 || c.physics_dt > 0.05))
    r.error(root["physics_dt"], "physics_dt must be in (0, 0.05] s");
  c.pose_sample_period = r.number(root, "pose_sample_period");
  const YAML::Node img = r.map(root, "image");
  r.check_keys(img, {"noise_sigma", "gain"}, "image");
  c.noise_sigma = r.number(img, "noise_sigma");
  c.gain = r.number(img, "gain");
  const YAML::Node col = r.map(root, "colours");
  r.check_keys(col, {"ball", "carpet", "line", "yellow", "sky_blue", "wall", "robot_body", "robot_shade", "team_red",
                     "team_blue"},
               "colours");
  auto rgb = [&](const char* key) {
    Rgb v{};
    const auto n = r.numbers(col, key, 3);
    std::uint8_t* channel[3] = {&v.r, &v.g, &v.b};
    bool reported = false;
    for (int i = 0; i < 3; ++i) {
      if ((n[i] < 0 || n[i] > 255) && !reported) {
        r.error(col[key], std::string("colour '") + key + "' components must be 0..255");
        reported = true;
      }
      *channel[i] = static_cast<std::uint8_t>(std::clamp(n[i], 0.0, 255.0));
    }
    return v;
  };
  Colours& k = c.colours;
  k.ball = rgb("ball");
  k.carpet = rgb("carpet");
  k.line = rgb("line");
  k.yellow = rgb("yellow");
  k.sky_blue = rgb("sky_blue");
  k.wall = rgb("wall");
  k.robot_body = rgb("robot_body");
  k.robot_shade = rgb("robot_shade");
  k.team_red = rgb("team_red");
  k.team_blue = rgb("team_blue");
  if (root["camera_realism"]) read_camera_realism(r, root["camera_realism"], c.realism);
  return r.result(std::move(c));
}

Result<SimParams> load_sim_params(const std::string& path) { return load_user_file(path, parse_sim_params); }

Result<SimSetup> load_sim_setup(const std::string& robot_path, const std::string& field_path, const std::string& sim_path) {
  auto robot = load_robot_config(robot_path);
  auto field = load_field_config(field_path);
  auto sim = load_sim_params(sim_path);
  Diagnostics d;
  for (auto* x : {&robot.diagnostics, &field.diagnostics, &sim.diagnostics}) d.insert(d.end(), x->begin(), x->end());
  if (!robot || !field || !sim) return Result<SimSetup>::failure(std::move(d));
  return Result<SimSetup>{SimSetup{std::move(*robot.value), std::move(*field.value), std::move(*sim.value)}, std::move(d)};
}

Result<SimSetup> load_default_sim_setup() {
  return load_sim_setup(default_robot_config_path(), default_field_config_path(), default_sim_params_path());
}

}  // namespace activa::platform
