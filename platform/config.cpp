#include "platform/config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/files/yaml_reader.hpp"

namespace activa::platform {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CameraMount read_camera(YamlReader& r, const YAML::Node& cams, const char* key, int w, int h) {
  CameraMount m;
  const YAML::Node c = r.map(cams, key);
  const auto p = r.numbers(c, "position", 3);
  m.position = Eigen::Vector3d(p[0], p[1], p[2]);
  m.pitch = r.number(c, "pitch") * kDeg;
  m.intrinsics.width = w;
  m.intrinsics.height = h;
  m.intrinsics.hfov = r.number(c, "hfov") * kDeg;
  m.intrinsics.vfov = r.number(c, "vfov") * kDeg;
  if (m.intrinsics.hfov <= 0 || m.intrinsics.hfov >= std::numbers::pi) r.error(c, "hfov must be in (0, 180) degrees");
  return m;
}

Posture read_posture(YamlReader& r, const YAML::Node& node, const JointTable& joints) {
  Posture p;
  if (!node) return p;
  if (!node.IsMap()) {
    r.error(node, "posture must be a map joint: degrees");
    return p;
  }
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    if (!joints.count(name)) {
      r.error(kv.first, "unknown joint '" + name + "'");
      continue;
    }
    p[name] = r.number(kv.second) * kDeg;
  }
  return p;
}

}  // namespace

Loaded<RobotConfig> load_robot_config(const std::string& path) {
  Loaded<RobotConfig> out;
  const YAML::Node root = load_yaml_file(path, out.errors);
  if (!out.errors.empty()) return out;
  YamlReader r(path);
  RobotConfig c;
  if (!root.IsMap()) {
    r.error(root, "robot config must be a map");
    out.errors = r.errors();
    return out;
  }
  c.name = r.string(root, "name", "robot");

  const YAML::Node b = r.map(root, "body");
  BodyDims& d = c.body;
  d.neck_offset_z = r.number(b, "neck_offset_z");
  d.hip_offset_y = r.number(b, "hip_offset_y");
  d.hip_offset_z = r.number(b, "hip_offset_z");
  d.thigh_length = r.number(b, "thigh_length");
  d.tibia_length = r.number(b, "tibia_length");
  d.foot_height = r.number(b, "foot_height");
  d.toe_length = r.number(b, "toe_length");
  d.heel_length = r.number(b, "heel_length");
  d.foot_radius = r.number(b, "foot_radius");
  d.collision_radius = r.number(b, "collision_radius");
  d.height = r.number(b, "height");
  d.width = r.number(b, "width");
  d.depth = r.number(b, "depth");
  d.fallen_torso_height = r.number(b, "fallen_torso_height");

  const YAML::Node cams = r.map(root, "cameras");
  const int w = r.integer(cams, "width", 640);
  const int h = r.integer(cams, "height", 480);
  if (w <= 0 || h <= 0 || w % 2) r.error(cams, "image width (even) and height must be positive");
  c.fps = r.number(cams, "fps");
  if (c.fps <= 0) r.error(cams, "fps must be positive");
  c.switch_latency = r.number(cams, "switch_latency");
  c.top = read_camera(r, cams, "top", w, h);
  c.bottom = read_camera(r, cams, "bottom", w, h);

  const YAML::Node joints = r.map(root, "joints");
  for (const auto& kv : joints) {
    JointRange jr;
    jr.min = r.number(kv.second, "min") * kDeg;
    jr.max = r.number(kv.second, "max") * kDeg;
    jr.max_speed = r.number(kv.second, "max_speed");
    if (jr.min > jr.max) r.error(kv.first, "joint min above max");
    if (jr.max_speed <= 0) r.error(kv.first, "max_speed must be positive");
    c.joints[kv.first.Scalar()] = jr;
  }
  for (const char* needed : {"HeadYaw", "HeadPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "RHipRoll",
                             "RHipPitch", "RKneePitch", "RAnklePitch", "LShoulderPitch", "RShoulderPitch"}) {
    if (!c.joints.count(needed)) r.error(joints, std::string("missing joint '") + needed + "'");
  }
  c.standing = read_posture(r, root["standing_posture"], c.joints);
  c.lying = read_posture(r, root["lying_posture"], c.joints);

  const YAML::Node wk = r.map(root, "walk");
  c.walk.limits.max_forward = r.number(wk, "max_forward");
  c.walk.limits.max_sideways = r.number(wk, "max_sideways");
  c.walk.limits.max_turn = r.number(wk, "max_turn");
  c.walk.max_accel_forward = r.number(wk, "max_accel_forward");
  c.walk.max_accel_sideways = r.number(wk, "max_accel_sideways");
  c.walk.max_accel_turn = r.number(wk, "max_accel_turn");
  c.walk.noise_relative = r.number(wk, "noise_relative", 0.0);
  c.walk.noise_turn_drift = r.number(wk, "noise_turn_drift", 0.0);
  c.walk.noise_period = r.number(wk, "noise_period", 0.5);
  if (c.walk.noise_period <= 0) r.error(wk, "noise_period must be positive");

  const YAML::Node f = r.map(root, "fall");
  c.fall.duration = r.number(f, "duration");
  c.fall.collision_speed = r.number(f, "collision_speed");
  c.fall.front_push_max = r.number(f, "front_push_max") * kDeg;
  c.fall.back_push_min = r.number(f, "back_push_min") * kDeg;
  c.fall.posture_tolerance = r.number(f, "posture_tolerance") * kDeg;

  const YAML::Node k = r.map(root, "kick");
  c.kick.gain = r.number(k, "gain");
  c.kick.max_ball_speed = r.number(k, "max_ball_speed");
  c.kick.min_foot_speed = r.number(k, "min_foot_speed");

  const YAML::Node s = r.map(root, "sonar");
  c.sonar.max_range = r.number(s, "max_range");
  c.sonar.min_range = r.number(s, "min_range");
  c.sonar.angle = r.number(s, "angle") * kDeg;
  c.sonar.cone = r.number(s, "cone") * kDeg;

  out.errors = r.errors();
  if (out.errors.empty()) out.value = std::move(c);
  return out;
}

namespace {
GoalColour read_goal_colour(YamlReader& r, const YAML::Node& goals, const char* key) {
  const std::string s = r.string(goals, key);
  if (s == "yellow") return GoalColour::Yellow;
  if (s == "sky_blue") return GoalColour::SkyBlue;
  r.error(goals[key] ? goals[key] : goals, "goal colour must be yellow or sky_blue, found '" + s + "'");
  return GoalColour::Yellow;
}
}  // namespace

Loaded<FieldConfig> load_field_config(const std::string& path) {
  Loaded<FieldConfig> out;
  const YAML::Node root = load_yaml_file(path, out.errors);
  if (!out.errors.empty()) return out;
  YamlReader r(path);
  FieldConfig c;
  if (!root.IsMap()) {
    r.error(root, "field config must be a map");
    out.errors = r.errors();
    return out;
  }
  c.name = r.string(root, "name", "field");
  c.length = r.number(root, "length");
  c.width = r.number(root, "width");
  c.line_width = r.number(root, "line_width");
  c.border = r.number(root, "border");
  c.centre_circle_radius = r.number(root, "centre_circle_radius");
  if (root["penalty_area"]) {
    const YAML::Node p = r.map(root, "penalty_area");
    c.penalty_area = r.boolean(p, "enabled", true);
    c.penalty_depth = r.number(p, "depth");
    c.penalty_width = r.number(p, "width");
  } else {
    c.penalty_area = false;
  }
  const YAML::Node g = r.map(root, "goal");
  c.goal_width = r.number(g, "width");
  c.goal_height = r.number(g, "height");
  c.goal_depth = r.number(g, "depth");
  c.post_diameter = r.number(g, "post_diameter");
  const YAML::Node gs = r.map(root, "goals");
  c.plus_x_goal = read_goal_colour(r, gs, "plus_x");
  c.minus_x_goal = read_goal_colour(r, gs, "minus_x");
  if (c.plus_x_goal == c.minus_x_goal) r.error(gs, "the two goals must have different colours");
  const YAML::Node b = r.map(root, "ball");
  c.ball_diameter = r.number(b, "diameter");
  c.ball_deceleration = r.number(b, "rolling_deceleration");
  c.ball_damping = r.number(b, "damping");
  c.ball_stop_speed = r.number(b, "stop_speed");
  c.restitution_post = r.number(b, "restitution_post");
  c.restitution_robot = r.number(b, "restitution_robot");
  c.restitution_goal_net = r.number(b, "restitution_goal_net");
  if (c.length <= 0 || c.width <= 0) r.error(root, "field length and width must be positive");
  out.errors = r.errors();
  if (out.errors.empty()) out.value = std::move(c);
  return out;
}

Loaded<SimParams> load_sim_params(const std::string& path) {
  Loaded<SimParams> out;
  const YAML::Node root = load_yaml_file(path, out.errors);
  if (!out.errors.empty()) return out;
  YamlReader r(path);
  SimParams c;
  if (!root.IsMap()) {
    r.error(root, "sim config must be a map");
    out.errors = r.errors();
    return out;
  }
  c.physics_dt = r.number(root, "physics_dt");
  if (c.physics_dt <= 0 || c.physics_dt > 0.05) r.error(root["physics_dt"], "physics_dt must be in (0, 0.05] s");
  c.pose_sample_period = r.number(root, "pose_sample_period");
  const YAML::Node img = r.map(root, "image");
  c.noise_sigma = r.number(img, "noise_sigma");
  c.gain = r.number(img, "gain");
  const YAML::Node col = r.map(root, "colours");
  auto rgb = [&](const char* key) {
    Rgb v{};
    const auto n = r.numbers(col, key, 3);
    std::uint8_t* channel[3] = {&v.r, &v.g, &v.b};
    for (int i = 0; i < 3; ++i) {
      if (n[i] < 0 || n[i] > 255) r.error(col[key], std::string("colour '") + key + "' components must be 0..255");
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
  out.errors = r.errors();
  if (out.errors.empty()) out.value = std::move(c);
  return out;
}

Loaded<SimSetup> load_sim_setup(const std::string& robot_path, const std::string& field_path,
                                const std::string& sim_path) {
  Loaded<SimSetup> out;
  auto robot = load_robot_config(robot_path);
  auto field = load_field_config(field_path);
  auto sim = load_sim_params(sim_path);
  for (auto* errs : {&robot.errors, &field.errors, &sim.errors}) out.errors.insert(out.errors.end(), errs->begin(), errs->end());
  if (out.errors.empty()) out.value = SimSetup{std::move(*robot.value), std::move(*field.value), std::move(*sim.value)};
  return out;
}

std::string platform_dir() { return ACTIVA_PLATFORM_DIR; }
std::string motions_dir() { return ACTIVA_MOTIONS_DIR; }
std::string default_robot_config_path() { return platform_dir() + "/config/nao_v32.yaml"; }
std::string default_field_config_path() { return platform_dir() + "/config/field_spl2009.yaml"; }
std::string default_sim_params_path() { return platform_dir() + "/config/sim_default.yaml"; }

Loaded<SimSetup> load_default_sim_setup() {
  return load_sim_setup(default_robot_config_path(), default_field_config_path(), default_sim_params_path());
}

}  // namespace activa::platform
