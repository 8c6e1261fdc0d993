// The field: lines, goals, ball and what the ball bounces off, loaded from YAML
// (platform/config/field_spl2009.yaml). Metres.
#pragma once

#include <cstdint>
#include <string>

#include "engine/files/result.hpp"

namespace activa::platform {

enum class GoalColour : std::uint8_t { Yellow, SkyBlue };

struct FieldConfig {
  std::string name;
  double length = 6.0;
  double width = 4.0;
  double line_width = 0.05;
  double border = 0.7;
  double centre_circle_radius = 0.6;
  bool penalty_area = true;
  double penalty_depth = 0.6;
  double penalty_width = 2.2;
  double penalty_mark_distance = 1.8;  // from the goal line to the penalty mark, where penalty shots are taken
  double goal_width = 1.4;
  double goal_height = 0.8;
  double goal_depth = 0.4;
  double post_diameter = 0.1;
  GoalColour plus_x_goal = GoalColour::SkyBlue;
  GoalColour minus_x_goal = GoalColour::Yellow;
  double ball_diameter = 0.065;
  double ball_deceleration = 0.5;
  double ball_damping = 0.3;
  double ball_stop_speed = 0.005;
  double restitution_post = 0.6;
  double restitution_robot = 0.35;
  double restitution_goal_net = 0.1;

  double half_length() const { return length / 2; }
  double half_width() const { return width / 2; }
  double ball_radius() const { return ball_diameter / 2; }
};

Result<FieldConfig> parse_field_config(const std::string& text, const std::string& file);
Result<FieldConfig> load_field_config(const std::string& path);

}  // namespace activa::platform
