#include "platform/robot_config.hpp"

#include <numbers>

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"
#include "platform/angles.hpp"

namespace activa::platform {
namespace {

CameraMount read_camera(YamlReader& r, const YAML::Node& cams, const char* key, int w, int h) {
  CameraMount m;
  const YAML::Node c = r.map(cams, key);
  r.check_keys(c, {"position", "pitch", "hfov", "vfov"}, std::string("camera '") + key + "'");
  const auto p = r.numbers(c, "position", 3);
  m.position = Eigen::Vector3d(p[0], p[1], p[2]);
  m.pitch = radians(r.number(c, "pitch"));
  m.intrinsics.width = w;
  m.intrinsics.height = h;
  m.intrinsics.hfov = radians(r.number(c, "hfov"));
  m.intrinsics.vfov = radians(r.number(c, "vfov"));
  if (r.has_number(c, "hfov") && (m.intrinsics.hfov <= 0 || m.intrinsics.hfov >= std::numbers::pi))
    r.error(c, "hfov must be in (0, 180) degrees");
  return m;
}

Posture read_posture(YamlReader& r, const YAML::Node& node, const JointTable& joints) {
  Posture p;
  if (!node) return p;
  if (!node.IsMap()) {
    r.error(node, "posture must be a map joint: degrees");
    return p;
  }
  each_entry(node, [&](const std::string& name, const YAML::Node& key, const YAML::Node& value) {
    if (!joints.count(name)) {
      r.error(key, "unknown joint '" + name + "'");
      return;
    }
    p[name] = radians(r.number(value));
  });
  return p;
}

}  // namespace

Result<RobotConfig> parse_robot_config(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "robot config must be a map");
  if (!root) return r.result(RobotConfig{});
  RobotConfig c;
  r.check_keys(root, {"name", "body", "cameras", "joints", "standing_posture", "lying_posture", "walk", "fall", "kick",
                      "sonar"});
  c.name = r.string(root, "name", "robot");

  const YAML::Node b = r.map(root, "body");
  r.check_keys(b,
               {"neck_offset_z", "hip_offset_y", "hip_offset_z", "thigh_length", "tibia_length", "foot_height",
                "toe_length", "heel_length", "foot_radius", "collision_radius", "height", "width", "depth",
                "fallen_torso_height"},
               "body");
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
  r.check_keys(cams, {"width", "height", "fps", "switch_latency", "top", "bottom"}, "cameras");
  const int w = r.integer(cams, "width", 640);
  const int h = r.integer(cams, "height", 480);
  if (w <= 0 || h <= 0 || w % 2) r.error(cams, "image width (even) and height must be positive");
  if (w > kMaxCameraSide || h > kMaxCameraSide)
    r.error(cams, "image width and height must be at most " + std::to_string(kMaxCameraSide), "limit.camera");
  c.fps = r.number(cams, "fps");
  if (r.has_number(cams, "fps") && c.fps <= 0) r.error(cams, "fps must be positive");
  c.switch_latency = r.number(cams, "switch_latency");
  c.top = read_camera(r, cams, "top", w, h);
  c.bottom = read_camera(r, cams, "bottom", w, h);

  const YAML::Node joints = r.map(root, "joints");
  each_entry(joints, [&](const std::string& name, const YAML::Node& key, const YAML::Node& value) {
    if (!value.IsMap()) {
      r.error(value, "joint '" + name + "' must be a map {min, max, max_speed}");
      return;
    }
    r.check_keys(value, {"min", "max", "max_speed"}, "joint '" + name + "'");
    JointRange jr;
    jr.min = radians(r.number(value, "min"));
    jr.max = radians(r.number(value, "max"));
    jr.max_speed = r.number(value, "max_speed");
    if (r.has_number(value, "min") && r.has_number(value, "max") && jr.min > jr.max) r.error(key, "joint min above max");
    if (r.has_number(value, "max_speed") && jr.max_speed <= 0) r.error(key, "max_speed must be positive");
    c.joints[name] = jr;
  });
  for (const char* needed : {"HeadYaw", "HeadPitch", "LHipRoll", "LHipPitch", "LKneePitch", "LAnklePitch", "RHipRoll",
                             "RHipPitch", "RKneePitch", "RAnklePitch", "LShoulderPitch", "RShoulderPitch"}) {
    if (joints.Mark().is_null()) break;  // no joints map at all: reported once above
    if (!c.joints.count(needed)) r.error(joints, std::string("missing joint '") + needed + "'");
  }
  c.standing = read_posture(r, root["standing_posture"], c.joints);
  c.lying = read_posture(r, root["lying_posture"], c.joints);

  const YAML::Node wk = r.map(root, "walk");
  r.check_keys(wk,
               {"max_forward", "max_sideways", "max_turn", "max_accel_forward", "max_accel_sideways", "max_accel_turn",
                "noise_relative", "noise_turn_drift", "noise_period"},
               "walk");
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
  r.check_keys(f, {"duration", "collision_speed", "front_push_max", "back_push_min", "posture_tolerance"}, "fall");
  c.fall.duration = r.number(f, "duration");
  c.fall.collision_speed = r.number(f, "collision_speed");
  c.fall.front_push_max = radians(r.number(f, "front_push_max"));
  c.fall.back_push_min = radians(r.number(f, "back_push_min"));
  c.fall.posture_tolerance = radians(r.number(f, "posture_tolerance"));

  const YAML::Node k = r.map(root, "kick");
  r.check_keys(k, {"gain", "max_ball_speed", "min_foot_speed"}, "kick");
  c.kick.gain = r.number(k, "gain");
  c.kick.max_ball_speed = r.number(k, "max_ball_speed");
  c.kick.min_foot_speed = r.number(k, "min_foot_speed");

  const YAML::Node s = r.map(root, "sonar");
  r.check_keys(s, {"max_range", "min_range", "angle", "cone"}, "sonar");
  c.sonar.max_range = r.number(s, "max_range");
  c.sonar.min_range = r.number(s, "min_range");
  c.sonar.angle = radians(r.number(s, "angle"));
  c.sonar.cone = radians(r.number(s, "cone"));
  return r.result(std::move(c));
}

Result<RobotConfig> load_robot_config(const std::string& path) { return load_user_file(path, parse_robot_config); }

}  // namespace activa::platform
