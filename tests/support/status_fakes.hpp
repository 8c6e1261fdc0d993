// Stand-ins for Inertial and Perception with the same names and the outputs robot_status.hpp
// reads, set by the test: for components that read what the robot knows of itself and the ball
// (GameState, Team) without a simulator.
#pragma once

#include "engine/core/component.hpp"

namespace activa::test {

struct FakeInertial : Component {
  FakeInertial() : Component("Inertial", 100) {}
  BoolOut fallen = bool_out("fallen");
  void step(const Context&) override {}
};

struct FakePerception : Component {
  FakePerception() : Component("Perception", 100) {}
  BoolOut ball_visible = bool_out("ball_visible");
  BoolOut ball_ground_valid = bool_out("ball_ground_valid");
  NumberOut ball_ground_x = number_out("ball_ground_x");
  NumberOut ball_ground_y = number_out("ball_ground_y");
  BoolOut pose_valid = bool_out("pose_valid");
  NumberOut pose_x = number_out("pose_x");
  NumberOut pose_y = number_out("pose_y");
  NumberOut pose_theta = number_out("pose_theta_deg");
  void step(const Context&) override {}
};

}  // namespace activa::test
