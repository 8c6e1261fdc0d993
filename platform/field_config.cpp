#include "platform/field_config.hpp"

#include "engine/files/user_file.hpp"
#include "engine/files/yaml_reader.hpp"

namespace activa::platform {
namespace {

GoalColour read_goal_colour(YamlReader& r, const YAML::Node& goals, const char* key) {
  const std::string s = r.string(goals, key);
  if (s == "yellow") return GoalColour::Yellow;
  if (s == "sky_blue") return GoalColour::SkyBlue;
  if (goals.IsMap() && goals[key] && goals[key].IsScalar())
    r.error(goals[key], "goal colour must be yellow or sky_blue, found '" + s + "'");
  return GoalColour::Yellow;
}

}  // namespace

Result<FieldConfig> parse_field_config(const std::string& text, const std::string& file) {
  YamlReader r(file);
  const YAML::Node root = r.parse_map(text, "field config must be a map");
  if (!root) return r.result(FieldConfig{});
  FieldConfig c;
  r.check_keys(root, {"name", "length", "width", "line_width", "border", "centre_circle_radius", "penalty_area", "goal",
                      "goals", "ball"});
  c.name = r.string(root, "name", "field");
  c.length = r.number(root, "length");
  c.width = r.number(root, "width");
  c.line_width = r.number(root, "line_width");
  c.border = r.number(root, "border");
  c.centre_circle_radius = r.number(root, "centre_circle_radius");
  if (root["penalty_area"]) {
    const YAML::Node p = r.map(root, "penalty_area");
    r.check_keys(p, {"enabled", "depth", "width", "mark_distance"}, "penalty_area");
    c.penalty_area = r.boolean(p, "enabled", true);
    c.penalty_depth = r.number(p, "depth");
    c.penalty_width = r.number(p, "width");
    c.penalty_mark_distance = r.number(p, "mark_distance", c.penalty_mark_distance);
  } else {
    c.penalty_area = false;
  }
  const YAML::Node g = r.map(root, "goal");
  r.check_keys(g, {"width", "height", "depth", "post_diameter"}, "goal");
  c.goal_width = r.number(g, "width");
  c.goal_height = r.number(g, "height");
  c.goal_depth = r.number(g, "depth");
  c.post_diameter = r.number(g, "post_diameter");
  const YAML::Node gs = r.map(root, "goals");
  r.check_keys(gs, {"plus_x", "minus_x"}, "goals");
  c.plus_x_goal = read_goal_colour(r, gs, "plus_x");
  c.minus_x_goal = read_goal_colour(r, gs, "minus_x");
  if (c.plus_x_goal == c.minus_x_goal && !r.failed()) r.error(gs, "the two goals must have different colours");
  const YAML::Node b = r.map(root, "ball");
  r.check_keys(b,
               {"diameter", "rolling_deceleration", "damping", "stop_speed", "restitution_post", "restitution_robot",
                "restitution_goal_net"},
               "ball");
  c.ball_diameter = r.number(b, "diameter");
  c.ball_deceleration = r.number(b, "rolling_deceleration");
  c.ball_damping = r.number(b, "damping");
  c.ball_stop_speed = r.number(b, "stop_speed");
  c.restitution_post = r.number(b, "restitution_post");
  c.restitution_robot = r.number(b, "restitution_robot");
  c.restitution_goal_net = r.number(b, "restitution_goal_net");
  if (r.has_number(root, "length") && r.has_number(root, "width") && (c.length <= 0 || c.width <= 0))
    r.error(root, "field length and width must be positive");
  return r.result(std::move(c));
}

Result<FieldConfig> load_field_config(const std::string& path) { return load_user_file(path, parse_field_config); }

}  // namespace activa::platform
