// The field as shapes: ground quads for the lines, posts as vertical cylinders, goal nets as
// wall segments. Shared by the physics, the camera renderer and the replay. World frame: origin
// at the centre spot, +x towards the plus_x goal, z up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "platform/field_config.hpp"

namespace activa::platform::sim {

struct GroundQuad {
  std::array<Eigen::Vector2d, 4> corners;  // convex, counter-clockwise
};

struct Post {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double height = 0.0;
};

struct Segment {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
};

struct GoalShape {
  int side = 1;                   // +1: at +x, -1: at -x
  GoalColour colour = GoalColour::Yellow;
  std::array<Post, 2> posts;      // [0] at -y, [1] at +y
  double crossbar_height = 0.0;   // top of the crossbar
  double bar_radius = 0.0;
};

struct FieldGeometry {
  explicit FieldGeometry(const FieldConfig& cfg);

  FieldConfig cfg;
  GroundQuad carpet;
  std::vector<GroundQuad> lines;  // white: boundary, centre line, centre circle, penalty areas
  std::array<GoalShape, 2> goals; // [0] at +x, [1] at -x
  std::vector<Segment> nets;      // goal back and side walls

  // The ball has fully crossed this goal's line between the posts.
  bool ball_in_goal(const GoalShape& g, const Eigen::Vector2d& ball) const;
  bool ball_out_of_field(const Eigen::Vector2d& ball) const;
  bool on_carpet(const Eigen::Vector2d& p, double margin) const;
};

}  // namespace activa::platform::sim
